#include "ramo/hal/canopen.hpp"

namespace ramo::hal::canopen {
namespace {

DecodeResult checkFrame(const CanFrame& f, std::uint32_t id, std::size_t len) {
  if (f.id != id) return DecodeResult::kWrongId;
  if (!f.plainStandard()) return DecodeResult::kWrongKind;
  if (f.len != len) return DecodeResult::kWrongLength;
  return DecodeResult::kOk;
}

CanFrame sdoFrame(std::uint32_t id, std::uint8_t cmd, std::uint16_t index, std::uint8_t sub) {
  CanFrame f;
  f.id = id;
  f.len = 8;
  f.data[0] = cmd;
  putU16(f, 1, index);
  f.data[3] = sub;
  return f;
}

}  // namespace

CobId classifyCobId(std::uint32_t id) {
  CobId c;
  if (id > kStandardIdMask) return c;
  if (id == cob::kNmt) return {CobFunction::kNmt, 0};
  if (id == cob::kSync) return {CobFunction::kSync, 0};
  if (id == cob::kTime) return {CobFunction::kTime, 0};
  const std::uint32_t base = id & 0x780u;
  const auto node = static_cast<std::uint8_t>(id & 0x7Fu);
  if (node == 0) return c;
  static constexpr CobFunction kByBase[16] = {
      CobFunction::kUnknown, CobFunction::kEmcy,  CobFunction::kUnknown, CobFunction::kTpdo1,
      CobFunction::kRpdo1,   CobFunction::kTpdo2, CobFunction::kRpdo2,   CobFunction::kTpdo3,
      CobFunction::kRpdo3,   CobFunction::kTpdo4, CobFunction::kRpdo4,   CobFunction::kSdoTx,
      CobFunction::kSdoRx,   CobFunction::kUnknown, CobFunction::kHeartbeat, CobFunction::kUnknown};
  c.function = kByBase[base >> 7];
  c.node = c.function == CobFunction::kUnknown ? 0 : node;
  return c;
}

const char* toString(CobFunction f) {
  switch (f) {
    case CobFunction::kNmt: return "NMT";
    case CobFunction::kSync: return "SYNC";
    case CobFunction::kEmcy: return "EMCY";
    case CobFunction::kTime: return "TIME";
    case CobFunction::kTpdo1: return "TPDO1";
    case CobFunction::kRpdo1: return "RPDO1";
    case CobFunction::kTpdo2: return "TPDO2";
    case CobFunction::kRpdo2: return "RPDO2";
    case CobFunction::kTpdo3: return "TPDO3";
    case CobFunction::kRpdo3: return "RPDO3";
    case CobFunction::kTpdo4: return "TPDO4";
    case CobFunction::kRpdo4: return "RPDO4";
    case CobFunction::kSdoTx: return "SDO tx";
    case CobFunction::kSdoRx: return "SDO rx";
    case CobFunction::kHeartbeat: return "heartbeat";
    case CobFunction::kUnknown: return "unknown";
  }
  return "?";
}

const char* toString(DecodeResult r) {
  switch (r) {
    case DecodeResult::kOk: return "ok";
    case DecodeResult::kWrongId: return "wrong COB-ID";
    case DecodeResult::kWrongKind: return "wrong frame kind (RTR/FD/extended/error)";
    case DecodeResult::kWrongLength: return "wrong length";
    case DecodeResult::kBadValue: return "bad value";
  }
  return "?";
}

const char* toString(NmtCommand c) {
  switch (c) {
    case NmtCommand::kStart: return "start";
    case NmtCommand::kStop: return "stop";
    case NmtCommand::kEnterPreOperational: return "enter pre-operational";
    case NmtCommand::kResetNode: return "reset node";
    case NmtCommand::kResetCommunication: return "reset communication";
  }
  return "?";
}

const char* toString(NmtState s) {
  switch (s) {
    case NmtState::kBootUp: return "boot-up";
    case NmtState::kStopped: return "stopped";
    case NmtState::kOperational: return "operational";
    case NmtState::kPreOperational: return "pre-operational";
    case NmtState::kUnknown: return "unknown";
  }
  return "?";
}

CanFrame encodeNmt(NmtCommand cmd, std::uint8_t node) {
  return makeFrame(cob::kNmt, {static_cast<std::uint8_t>(cmd), node});
}

DecodeResult decodeNmt(const CanFrame& f, NmtCommand& cmd, std::uint8_t& node) {
  const DecodeResult r = checkFrame(f, cob::kNmt, 2);
  if (r != DecodeResult::kOk) return r;
  const std::uint8_t c = f.data[0];
  if ((c != 0x01 && c != 0x02 && c != 0x80 && c != 0x81 && c != 0x82) || f.data[1] > 127) return DecodeResult::kBadValue;
  cmd = static_cast<NmtCommand>(c);
  node = f.data[1];
  return DecodeResult::kOk;
}

CanFrame encodeSync(std::uint8_t counter) {
  CanFrame f;
  f.id = cob::kSync;
  if (counter != 0) {
    f.len = 1;
    f.data[0] = counter;
  }
  return f;
}

DecodeResult decodeSync(const CanFrame& f, std::uint8_t& counter) {
  if (f.id != cob::kSync) return DecodeResult::kWrongId;
  if (!f.plainStandard()) return DecodeResult::kWrongKind;
  if (f.len > 1) return DecodeResult::kWrongLength;
  counter = f.len == 1 ? f.data[0] : 0;
  if (f.len == 1 && (counter == 0 || counter > 240)) return DecodeResult::kBadValue;
  return DecodeResult::kOk;
}

CanFrame encodeHeartbeat(std::uint8_t node, NmtState s) {
  return makeFrame(cob::kHeartbeat + node, {static_cast<std::uint8_t>(s)});
}

DecodeResult decodeHeartbeat(const CanFrame& f, std::uint8_t node, NmtState& s) {
  const DecodeResult r = checkFrame(f, cob::kHeartbeat + node, 1);
  if (r != DecodeResult::kOk) return r;
  const std::uint8_t v = f.data[0] & 0x7Fu;
  if (v != 0x00 && v != 0x04 && v != 0x05 && v != 0x7F) return DecodeResult::kBadValue;
  s = static_cast<NmtState>(v);
  return DecodeResult::kOk;
}

CanFrame encodeEmcy(std::uint8_t node, const Emcy& e) {
  CanFrame f;
  f.id = cob::kEmcy + node;
  f.len = 8;
  putU16(f, 0, e.code);
  f.data[2] = e.error_register;
  for (std::size_t i = 0; i < 5; ++i) f.data[3 + i] = e.vendor[i];
  return f;
}

DecodeResult decodeEmcy(const CanFrame& f, std::uint8_t node, Emcy& e) {
  const DecodeResult r = checkFrame(f, cob::kEmcy + node, 8);
  if (r != DecodeResult::kOk) return r;
  e.code = getU16(f, 0);
  e.error_register = f.data[2];
  for (std::size_t i = 0; i < 5; ++i) e.vendor[i] = f.data[3 + i];
  return DecodeResult::kOk;
}

const char* emcyText(std::uint16_t code) {
  switch (code) {
    case 0x0000: return "error reset / no error";
    case 0x1000: return "generic error";
    case 0x2100: return "current, device input side";
    case 0x2200: return "current inside the device";
    case 0x2300: return "current, device output side";
    case 0x2310: return "continuous over-current";
    case 0x2320: return "short circuit / earth leakage";
    case 0x2330: return "earth leakage";
    case 0x2340: return "short circuit";
    case 0x3100: return "mains voltage";
    case 0x3200: return "voltage inside the device";
    case 0x3210: return "DC link over-voltage";
    case 0x3220: return "DC link under-voltage";
    case 0x3300: return "output voltage";
    case 0x4000: return "temperature";
    case 0x4100: return "ambient temperature";
    case 0x4200: return "device temperature";
    case 0x4210: return "excess temperature, device";
    case 0x4300: return "drive temperature";
    case 0x4310: return "excess temperature, drive";
    case 0x5000: return "device hardware";
    case 0x5100: return "device hardware, supply";
    case 0x5530: return "data storage (EEPROM)";
    case 0x6000: return "device software";
    case 0x6010: return "software reset (watchdog)";
    case 0x6100: return "internal software";
    case 0x6320: return "parameter error";
    case 0x7000: return "additional modules";
    case 0x7121: return "motor blocked";
    case 0x7300: return "sensor";
    case 0x7305: return "incremental sensor 1 fault";
    case 0x7310: return "speed sensor";
    case 0x7320: return "position sensor";
    case 0x8000: return "monitoring";
    case 0x8100: return "communication";
    case 0x8110: return "CAN overrun (objects lost)";
    case 0x8120: return "CAN in error passive mode";
    case 0x8130: return "life guard or heartbeat error";
    case 0x8140: return "recovered from bus-off";
    case 0x8150: return "CAN-ID collision";
    case 0x8210: return "PDO not processed due to length error";
    case 0x8220: return "PDO length exceeded";
    case 0x8250: return "RPDO timeout";
    case 0x8400: return "velocity speed controller";
    case 0x8500: return "position controller";
    case 0x8600: return "positioning controller";
    case 0x8611: return "following error";
    case 0x8612: return "reference limit";
    case 0x9000: return "external error";
    case 0xF000: return "additional functions";
    case 0xFF00: return "device specific";
    default: break;
  }
  switch (code >> 12) {
    case 0x1: return "generic error";
    case 0x2: return "current";
    case 0x3: return "voltage";
    case 0x4: return "temperature";
    case 0x5: return "device hardware";
    case 0x6: return "device software";
    case 0x7: return "additional modules";
    case 0x8: return "monitoring";
    case 0x9: return "external error";
    case 0xF: return (code >> 8) == 0xFF ? "device specific" : "additional functions";
    default: return "reserved error code";
  }
}

const char* errorRegisterBitText(int bit) {
  static constexpr const char* kBits[8] = {"generic", "current", "voltage", "temperature",
                                           "communication", "device profile", "reserved", "manufacturer"};
  return bit >= 0 && bit < 8 ? kBits[bit] : "?";
}

CanFrame encodeSdoDownload(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                           std::uint8_t size) {
  const std::uint8_t n = size == 1 || size == 2 || size == 4 ? size : 4;
  CanFrame f = sdoFrame(cob::kSdoRx + node, static_cast<std::uint8_t>(0x23u | ((4u - n) << 2)), index, sub);
  for (std::size_t i = 0; i < n; ++i) f.data[4 + i] = static_cast<std::uint8_t>((value >> (8 * i)) & 0xFFu);
  return f;
}

CanFrame encodeSdoUpload(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  return sdoFrame(cob::kSdoRx + node, 0x40, index, sub);
}

CanFrame encodeSdoDownloadResponse(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  return sdoFrame(cob::kSdoTx + node, 0x60, index, sub);
}

CanFrame encodeSdoUploadResponse(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                                 std::uint8_t size) {
  const std::uint8_t n = size == 1 || size == 2 || size == 4 ? size : 4;
  CanFrame f = sdoFrame(cob::kSdoTx + node, static_cast<std::uint8_t>(0x43u | ((4u - n) << 2)), index, sub);
  for (std::size_t i = 0; i < n; ++i) f.data[4 + i] = static_cast<std::uint8_t>((value >> (8 * i)) & 0xFFu);
  return f;
}

CanFrame encodeSdoAbort(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t code, bool from_server) {
  CanFrame f = sdoFrame((from_server ? cob::kSdoTx : cob::kSdoRx) + node, 0x80, index, sub);
  putU32(f, 4, code);
  return f;
}

DecodeResult decodeSdo(const CanFrame& f, std::uint8_t node, SdoMessage& m) {
  const bool from_server = f.id == cob::kSdoTx + node;
  if (!from_server && f.id != cob::kSdoRx + node) return DecodeResult::kWrongId;
  if (!f.plainStandard()) return DecodeResult::kWrongKind;
  if (f.len != 8) return DecodeResult::kWrongLength;
  m = SdoMessage{};
  m.from_server = from_server;
  m.index = getU16(f, 1);
  m.subindex = f.data[3];
  const std::uint8_t b0 = f.data[0];
  const unsigned cs = b0 >> 5;
  const bool e = (b0 & 0x02) != 0, s = (b0 & 0x01) != 0;
  const auto n = static_cast<std::uint8_t>(s ? 4u - ((b0 >> 2) & 0x3u) : 0u);
  const auto expeditedValue = [&] {
    std::uint32_t v = getU32(f, 4);
    if (n > 0 && n < 4) v &= (1u << (8u * n)) - 1u;
    return v;
  };
  if (cs == 4) {
    m.kind = SdoKind::kAbort;
    m.abort_code = getU32(f, 4);
  } else if (!from_server && cs == 1 && e) {
    m.kind = SdoKind::kDownloadRequest;
    m.size = n;
    m.value = expeditedValue();
  } else if (!from_server && cs == 2) {
    m.kind = SdoKind::kUploadRequest;
  } else if (from_server && cs == 3) {
    m.kind = SdoKind::kDownloadResponse;
  } else if (from_server && cs == 2 && e) {
    m.kind = SdoKind::kUploadResponse;
    m.size = n;
    m.value = expeditedValue();
  } else {
    m.kind = SdoKind::kOther;
  }
  return DecodeResult::kOk;
}

const char* sdoAbortText(std::uint32_t code) {
  switch (code) {
    case 0x05030000: return "toggle bit not alternated";
    case 0x05040000: return "SDO protocol timed out";
    case 0x05040001: return "client/server command specifier not valid or unknown";
    case 0x05040002: return "invalid block size";
    case 0x05040003: return "invalid sequence number";
    case 0x05040004: return "CRC error";
    case 0x05040005: return "out of memory";
    case 0x06010000: return "unsupported access to an object";
    case 0x06010001: return "attempt to read a write only object";
    case 0x06010002: return "attempt to write a read only object";
    case 0x06020000: return "object does not exist in the object dictionary";
    case 0x06040041: return "object cannot be mapped to the PDO";
    case 0x06040042: return "the number and length of the objects to be mapped would exceed PDO length";
    case 0x06040043: return "general parameter incompatibility";
    case 0x06040047: return "general internal incompatibility in the device";
    case 0x06060000: return "access failed due to a hardware error";
    case 0x06070010: return "data type does not match, length of service parameter does not match";
    case 0x06070012: return "data type does not match, length of service parameter too high";
    case 0x06070013: return "data type does not match, length of service parameter too low";
    case 0x06090011: return "sub-index does not exist";
    case 0x06090030: return "invalid value for parameter (download only)";
    case 0x06090031: return "value of parameter written too high";
    case 0x06090032: return "value of parameter written too low";
    case 0x06090036: return "maximum value is less than minimum value";
    case 0x060A0023: return "resource not available: SDO connection";
    case 0x08000000: return "general error";
    case 0x08000020: return "data cannot be transferred or stored to the application";
    case 0x08000021: return "data cannot be transferred or stored because of local control";
    case 0x08000022: return "data cannot be transferred or stored because of the present device state";
    case 0x08000023: return "object dictionary dynamic generation fails or no object dictionary is present";
    case 0x08000024: return "no data available";
    default: return "unknown abort code";
  }
}

const char* objectName(std::uint16_t index) {
  switch (index) {
    case 0x1000: return "device type";
    case 0x1001: return "error register";
    case 0x1017: return "producer heartbeat time";
    case 0x1018: return "identity";
    case 0x1400: return "RPDO1 communication";
    case 0x1401: return "RPDO2 communication";
    case 0x1600: return "RPDO1 mapping";
    case 0x1601: return "RPDO2 mapping";
    case 0x1800: return "TPDO1 communication";
    case 0x1801: return "TPDO2 communication";
    case 0x1802: return "TPDO3 communication";
    case 0x1803: return "TPDO4 communication";
    case 0x1A00: return "TPDO1 mapping";
    case 0x1A01: return "TPDO2 mapping";
    case 0x603F: return "error code";
    case 0x6040: return "controlword";
    case 0x6041: return "statusword";
    case 0x6060: return "modes of operation";
    case 0x6061: return "modes of operation display";
    case 0x6064: return "position actual value";
    case 0x606C: return "velocity actual value";
    case 0x607A: return "target position";
    case 0x60C2: return "interpolation time period";
    default: return "";
  }
}

}  // namespace ramo::hal::canopen
