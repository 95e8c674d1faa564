#pragma once
/// CANopen (CiA 301) frame codecs: COB-IDs of the predefined connection set, NMT, SYNC,
/// heartbeat, EMCY and expedited SDO. Pure functions on CanFrame: no allocation, no
/// throw. Every decoder checks the frame kind (classical, 11-bit, data frame) and the
/// exact length, and returns a DecodeResult.

#include <array>
#include <cstdint>

#include "ramo/hal/can_frame.hpp"

namespace ramo::hal::canopen {

/// Function codes of the predefined connection set (COB-ID = base + node id).
namespace cob {
constexpr std::uint32_t kNmt = 0x000;
constexpr std::uint32_t kSync = 0x080;
constexpr std::uint32_t kEmcy = 0x080;   ///< + node (1..127)
constexpr std::uint32_t kTime = 0x100;
constexpr std::uint32_t kTpdo1 = 0x180;
constexpr std::uint32_t kRpdo1 = 0x200;
constexpr std::uint32_t kTpdo2 = 0x280;
constexpr std::uint32_t kRpdo2 = 0x300;
constexpr std::uint32_t kTpdo3 = 0x380;
constexpr std::uint32_t kRpdo3 = 0x400;
constexpr std::uint32_t kTpdo4 = 0x480;
constexpr std::uint32_t kRpdo4 = 0x500;
constexpr std::uint32_t kSdoTx = 0x580;  ///< server (drive) -> client (us)
constexpr std::uint32_t kSdoRx = 0x600;  ///< client (us) -> server (drive)
constexpr std::uint32_t kHeartbeat = 0x700;
}  // namespace cob

enum class CobFunction : std::uint8_t {
  kNmt, kSync, kEmcy, kTime, kTpdo1, kRpdo1, kTpdo2, kRpdo2, kTpdo3, kRpdo3, kTpdo4, kRpdo4,
  kSdoTx, kSdoRx, kHeartbeat, kUnknown,
};

struct CobId {
  CobFunction function = CobFunction::kUnknown;
  std::uint8_t node = 0;  ///< 1..127 for node-specific objects, 0 otherwise
};

/// Classifies an 11-bit identifier by the predefined connection set.
[[nodiscard]] CobId classifyCobId(std::uint32_t id);
[[nodiscard]] const char* toString(CobFunction f);

enum class DecodeResult : int {
  kOk = 0,
  kWrongId = -1,      ///< not this object (other function code or node)
  kWrongKind = -2,    ///< extended, remote, error or FD frame
  kWrongLength = -3,  ///< payload length differs from the object's
  kBadValue = -4,     ///< length right, content not a valid encoding (e.g. unknown NMT state)
};
[[nodiscard]] const char* toString(DecodeResult r);

// --- NMT -------------------------------------------------------------------------------
enum class NmtCommand : std::uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kEnterPreOperational = 0x80,
  kResetNode = 0x81,
  kResetCommunication = 0x82,
};
/// Node state in a heartbeat.
enum class NmtState : std::uint8_t {
  kBootUp = 0x00,
  kStopped = 0x04,
  kOperational = 0x05,
  kPreOperational = 0x7F,
  kUnknown = 0xFF,  ///< never heard
};
[[nodiscard]] const char* toString(NmtCommand c);
[[nodiscard]] const char* toString(NmtState s);

/// NMT command to `node` (0 = all nodes).
[[nodiscard]] CanFrame encodeNmt(NmtCommand cmd, std::uint8_t node);
[[nodiscard]] DecodeResult decodeNmt(const CanFrame& f, NmtCommand& cmd, std::uint8_t& node);

// --- SYNC -------------------------------------------------------------------------------
/// SYNC without counter (len 0), or with a counter 1..240 (len 1) when counter != 0.
[[nodiscard]] CanFrame encodeSync(std::uint8_t counter = 0);
[[nodiscard]] DecodeResult decodeSync(const CanFrame& f, std::uint8_t& counter);

// --- heartbeat --------------------------------------------------------------------------
[[nodiscard]] CanFrame encodeHeartbeat(std::uint8_t node, NmtState s);
/// `node` of the frame must be `node` (1..127); the state byte's toggle bit is ignored.
[[nodiscard]] DecodeResult decodeHeartbeat(const CanFrame& f, std::uint8_t node, NmtState& s);

// --- EMCY -------------------------------------------------------------------------------
struct Emcy {
  std::uint16_t code = 0;            ///< emergency error code (0x0000 = error reset / no error)
  std::uint8_t error_register = 0;   ///< object 0x1001
  std::array<std::uint8_t, 5> vendor{};  ///< manufacturer-specific bytes
};
[[nodiscard]] CanFrame encodeEmcy(std::uint8_t node, const Emcy& e);
/// 8 data bytes (CiA 301); a shorter EMCY is kWrongLength.
[[nodiscard]] DecodeResult decodeEmcy(const CanFrame& f, std::uint8_t node, Emcy& e);
/// Text for an error code: the exact CiA 301/402 meaning for common codes, else its class.
[[nodiscard]] const char* emcyText(std::uint16_t code);
/// Text of one bit of the error register (bit 0..7).
[[nodiscard]] const char* errorRegisterBitText(int bit);

// --- SDO (expedited) --------------------------------------------------------------------
enum class SdoKind : std::uint8_t {
  kDownloadRequest,   ///< client -> server, write (expedited)
  kDownloadResponse,  ///< server -> client, write confirmed
  kUploadRequest,     ///< client -> server, read
  kUploadResponse,    ///< server -> client, read result (expedited)
  kAbort,             ///< either direction, abort code in abort_code
  kOther,             ///< segmented / block transfer frames (not used by ramo)
};
struct SdoMessage {
  SdoKind kind = SdoKind::kOther;
  bool from_server = false;  ///< 0x580 + node (true) or 0x600 + node (false)
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::uint32_t value = 0;   ///< expedited data, little endian, `size` bytes valid
  std::uint8_t size = 0;     ///< 1..4, 0 when the frame does not say
  std::uint32_t abort_code = 0;
};
/// Expedited write of `size` (1, 2 or 4) bytes to node's object index:subindex.
[[nodiscard]] CanFrame encodeSdoDownload(std::uint8_t node, std::uint16_t index, std::uint8_t subindex,
                                         std::uint32_t value, std::uint8_t size);
[[nodiscard]] CanFrame encodeSdoUpload(std::uint8_t node, std::uint16_t index, std::uint8_t subindex);
/// Server side (simulated drives): write confirmed.
[[nodiscard]] CanFrame encodeSdoDownloadResponse(std::uint8_t node, std::uint16_t index, std::uint8_t subindex);
[[nodiscard]] CanFrame encodeSdoUploadResponse(std::uint8_t node, std::uint16_t index, std::uint8_t subindex,
                                               std::uint32_t value, std::uint8_t size);
[[nodiscard]] CanFrame encodeSdoAbort(std::uint8_t node, std::uint16_t index, std::uint8_t subindex,
                                      std::uint32_t code, bool from_server);
/// Either direction of node's SDO channel; 8 data bytes.
[[nodiscard]] DecodeResult decodeSdo(const CanFrame& f, std::uint8_t node, SdoMessage& m);
/// Text of an SDO abort code (CiA 301 table), "unknown abort code" otherwise.
[[nodiscard]] const char* sdoAbortText(std::uint32_t code);
/// Name of a CiA 301 / 402 object ramo uses ("modes of operation", ...), "" otherwise.
[[nodiscard]] const char* objectName(std::uint16_t index);

}  // namespace ramo::hal::canopen
