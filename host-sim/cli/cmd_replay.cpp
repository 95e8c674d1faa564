// ramo replay LOG [--bus bus.yaml] [--decode]
//
// Reads a candump -l log and prints one line per frame: time since the first frame (s),
// bus, interface, node, and with --decode what the frame says (CiA 402 PDOs in rad, SDO,
// NMT, SYNC, heartbeat, EMCY, skin cells, error frames, unknown). Malformed lines are
// reported on stderr with their line number; the exit code is then 2.
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "commands.hpp"
#include "ramo/config/file_check.hpp"
#include "ramo/config/bus_loader.hpp"
#include "ramo/hal/candump.hpp"
#include "ramo/hal/canopen.hpp"
#include "ramo/hal/cia402.hpp"
#include "ramo/hal/error_frame.hpp"
#include "ramo/hal/skin.hpp"

namespace ramo::cli {
namespace {

using namespace ramo::hal;

struct ReplayOptions {
  std::string log, bus;
  bool decode = false;
};

std::string hexBytes(const CanFrame& f) {
  std::string s;
  char b[4];
  for (std::size_t i = 0; i < f.len && !f.remote(); ++i) {
    std::snprintf(b, sizeof b, "%s%02X", i == 0 ? "" : " ", f.data[i]);
    s += b;
  }
  return s;
}

std::string errorFrameText(const CanFrame& f) {
  const ErrorFrameInfo e = decodeErrorFrame(f);
  std::string s = "error frame:";
  if (e.bus_off) s += " bus-off";
  if (e.restarted) s += " controller restarted";
  if (e.controller) {
    s += " controller";
    if (e.rx_overflow) s += " rx-overflow";
    if (e.tx_overflow) s += " tx-overflow";
    if (e.reports_state && !e.bus_off && !e.restarted) s += std::string(" ") + toString(e.reported_state);
  }
  if (e.protocol) s += " protocol-violation";
  if (e.bus_error) s += " bus-error";
  if (e.no_ack) s += " no-ack";
  if (e.lost_arbitration) s += " lost-arbitration";
  if (e.tx_timeout) s += " tx-timeout";
  if (e.transceiver) s += " transceiver";
  if (e.counters_valid) s += " tec " + std::to_string(e.tec) + " rec " + std::to_string(e.rec);
  return s;
}

class Decoder {
 public:
  explicit Decoder(const config::BusConfig* cfg) : cfg_(cfg) {
    if (cfg_ == nullptr) return;
    for (const config::BusEntry& b : cfg_->buses) {
      if (b.skin) skins_.emplace(b.interface, std::make_unique<SkinDecoder>(b.skin->skin));
    }
  }

  std::string describe(const CandumpRecord& r, const config::BusEntry* bus) {
    const CanFrame& f = r.frame;
    if (f.error()) return "- " + errorFrameText(f);
    if (bus != nullptr && bus->skin && bus->drives.empty()) return skin(r, *bus);
    if (f.extended()) return "- extended 0x" + hex(f.id, 8) + " [" + std::to_string(f.len) + "] " + hexBytes(f);
    if (f.fd()) return "- CAN FD 0x" + hex(f.id, 3) + " [" + std::to_string(f.len) + "] " + hexBytes(f);
    const canopen::CobId c = canopen::classifyCobId(f.id);
    const config::DriveEntry* d = nullptr;
    if (bus != nullptr) {
      for (const config::DriveEntry& e : bus->drives) {
        if (e.drive.node_id == c.node) d = &e;
      }
    }
    std::string who = c.node == 0 ? "-" : "node " + std::to_string(c.node) + (d != nullptr ? " " + d->joint : "");
    if (c.node != 0 && d == nullptr && bus != nullptr) who += " (not in bus.yaml)";
    return who + " " + canopenText(f, c, d);
  }

 private:
  static std::string hex(std::uint32_t v, int digits) {
    char b[16];
    std::snprintf(b, sizeof b, "%0*" PRIX32, digits, v);
    return b;
  }
  static std::string wrongLength(const CanFrame& f, const char* what, int want) {
    return std::string(what) + " wrong length " + std::to_string(f.len) + " (expected " + std::to_string(want) + ")";
  }
  static std::string rad(const config::DriveEntry* d, std::int32_t counts) {
    char b[64];
    if (d != nullptr) {
      std::snprintf(b, sizeof b, "%.4f rad", d->drive.scale.toRad(counts));
    } else {
      std::snprintf(b, sizeof b, "%" PRId32 " counts", counts);
    }
    return b;
  }

  std::string canopenText(const CanFrame& f, const canopen::CobId& c, const config::DriveEntry* d) {
    using canopen::CobFunction;
    using canopen::DecodeResult;
    if (f.remote()) return std::string(toString(c.function)) + " remote request (RTR, len " + std::to_string(f.len) + ")";
    char b[256];
    switch (c.function) {
      case CobFunction::kNmt: {
        canopen::NmtCommand cmd{};
        std::uint8_t node = 0;
        if (canopen::decodeNmt(f, cmd, node) != DecodeResult::kOk) return "NMT malformed [" + hexBytes(f) + "]";
        return std::string("NMT ") + toString(cmd) + (node == 0 ? " all nodes" : " node " + std::to_string(node));
      }
      case CobFunction::kSync: {
        std::uint8_t counter = 0;
        if (canopen::decodeSync(f, counter) != DecodeResult::kOk) return "SYNC malformed [" + hexBytes(f) + "]";
        return counter == 0 ? "SYNC" : "SYNC counter " + std::to_string(counter);
      }
      case CobFunction::kEmcy: {
        canopen::Emcy e;
        if (canopen::decodeEmcy(f, c.node, e) != DecodeResult::kOk) return wrongLength(f, "EMCY", 8);
        std::string regs;
        for (int bit = 0; bit < 8; ++bit) {
          if ((e.error_register >> bit) & 1) regs += std::string(regs.empty() ? "" : ", ") + canopen::errorRegisterBitText(bit);
        }
        std::snprintf(b, sizeof b, "EMCY 0x%04X %s, error register 0x%02X%s%s%s", e.code, canopen::emcyText(e.code),
                      e.error_register, regs.empty() ? "" : " (", regs.c_str(), regs.empty() ? "" : ")");
        return b;
      }
      case CobFunction::kTpdo1: {
        Tpdo1 p;
        if (decodeTpdo1(f, c.node, p) != DecodeResult::kOk) return wrongLength(f, "TPDO1", 6);
        std::snprintf(b, sizeof b, "statusword 0x%04X %s, actual position %s%s", p.statusword,
                      toString(decodeStatusword(p.statusword)), rad(d, p.position_counts).c_str(),
                      (p.statusword & statusword::kFollowingError) != 0 ? ", following error" : "");
        return b;
      }
      case CobFunction::kTpdo2: {
        Tpdo2 p;
        if (decodeTpdo2(f, c.node, p) != DecodeResult::kOk) return wrongLength(f, "TPDO2", 4);
        if (d != nullptr) {
          std::snprintf(b, sizeof b, "actual velocity %.4f rad/s", d->drive.scale.toRadPerS(p.velocity_counts_s));
        } else {
          std::snprintf(b, sizeof b, "actual velocity %" PRId32 " counts/s", p.velocity_counts_s);
        }
        return b;
      }
      case CobFunction::kRpdo1: {
        Rpdo1 p;
        if (decodeRpdo1(f, c.node, p) != DecodeResult::kOk) return wrongLength(f, "RPDO1", 6);
        std::snprintf(b, sizeof b, "controlword 0x%04X %s, target position %s", p.controlword,
                      controlwordText(p.controlword), rad(d, p.target_counts).c_str());
        return b;
      }
      case CobFunction::kSdoRx:
      case CobFunction::kSdoTx: {
        canopen::SdoMessage m;
        if (canopen::decodeSdo(f, c.node, m) != DecodeResult::kOk) return wrongLength(f, "SDO", 8);
        const char* name = canopen::objectName(m.index);
        char obj[96];
        std::snprintf(obj, sizeof obj, "0x%04X:%02X%s%s%s", m.index, m.subindex, name[0] != 0 ? " (" : "", name,
                      name[0] != 0 ? ")" : "");
        switch (m.kind) {
          case canopen::SdoKind::kDownloadRequest:
            std::snprintf(b, sizeof b, "SDO write %s = 0x%" PRIX32 " (%u B)", obj, m.value, m.size);
            break;
          case canopen::SdoKind::kDownloadResponse: std::snprintf(b, sizeof b, "SDO write confirmed %s", obj); break;
          case canopen::SdoKind::kUploadRequest: std::snprintf(b, sizeof b, "SDO read %s", obj); break;
          case canopen::SdoKind::kUploadResponse:
            std::snprintf(b, sizeof b, "SDO read %s = 0x%" PRIX32, obj, m.value);
            break;
          case canopen::SdoKind::kAbort:
            std::snprintf(b, sizeof b, "SDO abort %s 0x%08" PRIX32 " %s (%s)", obj, m.abort_code,
                          canopen::sdoAbortText(m.abort_code), m.from_server ? "by the drive" : "by the master");
            break;
          case canopen::SdoKind::kOther:
            std::snprintf(b, sizeof b, "SDO segmented/block transfer %s [%s]", obj, hexBytes(f).c_str());
            break;
        }
        return b;
      }
      case CobFunction::kHeartbeat: {
        canopen::NmtState s{};
        const DecodeResult r = canopen::decodeHeartbeat(f, c.node, s);
        if (r == DecodeResult::kWrongLength) return wrongLength(f, "heartbeat", 1);
        if (r != DecodeResult::kOk) return "heartbeat invalid state [" + hexBytes(f) + "]";
        return std::string("heartbeat ") + toString(s);
      }
      default:
        return std::string("unknown ") + toString(c.function) + " 0x" + hex(f.id, 3) + " [" + std::to_string(f.len) +
               "] " + hexBytes(f);
    }
  }

  std::string skin(const CandumpRecord& r, const config::BusEntry& bus) {
    SkinDecoder& dec = *skins_.at(bus.interface);
    const auto cycle = static_cast<std::uint64_t>(r.time_us / static_cast<std::int64_t>(cfg_->cycle_period_s * 1e6));
    const SkinDecodeResult res = dec.onFrame(r.frame, cycle);
    if (res == SkinDecodeResult::kNotSkin) {
      return "- unknown 0x" + hex(r.frame.id, 3) + " [" + std::to_string(r.frame.len) + "] " + hexBytes(r.frame);
    }
    SkinSample s;
    const bool parsed = decodeSkinFrame(r.frame, s) == SkinDecodeResult::kOk;
    if (res != SkinDecodeResult::kOk) {
      return "cell " + (parsed ? std::to_string(s.cell_id) : "?") + " skin frame rejected: " + toString(res);
    }
    const SkinCellReading c = dec.cell(s.cell_id - bus.skin->skin.first_cell_id, cycle);
    std::string flags;
    const auto flag = [&](std::uint16_t bit, const char* name) {
      if ((c.flags & bit) != 0) flags += std::string(", ") + name;
    };
    flag(skin_flag::kValid, "valid");
    flag(skin_flag::kOutOfRange, "out of range");
    flag(skin_flag::kNoTarget, "no target");
    flag(skin_flag::kSensorFault, "sensor fault");
    flag(skin_flag::kSequenceGap, "sequence gap");
    char b[160];
    if (s.distance_mm == kSkinNoTarget) {
      std::snprintf(b, sizeof b, "cell %u skin no target, seq %u%s", s.cell_id, s.sequence, flags.c_str());
    } else {
      std::snprintf(b, sizeof b, "cell %u skin distance %.3f m, seq %u%s", s.cell_id, s.distance_mm * 1e-3, s.sequence,
                    flags.c_str());
    }
    return b;
  }

  const config::BusConfig* cfg_;
  std::map<std::string, std::unique_ptr<SkinDecoder>> skins_;
};

int runReplay(const ReplayOptions& o) {
  std::unique_ptr<config::BusConfig> cfg;
  if (!o.bus.empty()) cfg = std::make_unique<config::BusConfig>(config::loadBusConfig(o.bus));
  config::requireInputFile(o.log, "candump log");  // a FIFO or directory: exit 2, no hang
  std::ifstream in(o.log, std::ios::binary);
  if (!in) {
    std::cerr << "ramo replay: cannot read " << o.log << "\n";
    return kExitBadInput;
  }
  Decoder dec(cfg.get());
  std::string line;
  std::size_t lineno = 0, frames = 0, malformed = 0;
  std::int64_t first = 0;
  bool have_first = false;
  CandumpRecord r;
  std::string out;
  while (std::getline(in, line)) {
    ++lineno;
    const CandumpParseResult p = parseCandumpLine(line, r);
    if (p == CandumpParseResult::kBlank) continue;
    if (p != CandumpParseResult::kOk) {
      ++malformed;
      std::cerr << o.log << ":" << lineno << ": " << toString(p) << "\n";
      continue;
    }
    if (!have_first) {
      first = r.time_us;
      have_first = true;
    }
    ++frames;
    const std::string iface(r.ifaceName());
    const config::BusEntry* bus = cfg ? cfg->findInterface(iface) : nullptr;
    char head[96];
    std::snprintf(head, sizeof head, "%.6f %s %s ", static_cast<double>(r.time_us - first) * 1e-6,
                  bus != nullptr ? bus->name.c_str() : "?", iface.c_str());
    out = head;
    if (o.decode) {
      out += dec.describe(r, bus);
    } else {
      char raw[kCandumpMaxLine];
      CandumpRecord bare = r;
      bare.time_us = r.time_us - first;
      out += std::string(raw, formatCandumpLine(bare, raw));
    }
    if (r.direction != 0) out += std::string(" [") + r.direction + "]";
    std::cout << out << "\n";
  }
  std::cerr << "ramo replay: " << frames << " frames, " << malformed << " malformed lines\n";
  return malformed == 0 ? kExitOk : kExitBadInput;
}

void addReplayCommand(CLI::App& app, Runner& run) {
  auto opts = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand("replay", "print a candump -l log one frame per line, decoded with --decode");
  cmd->add_option("log", opts->log, "candump -l log file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--bus", opts->bus, "bus configuration (bus.yaml): names buses, joints and units")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--decode", opts->decode, "decode CANopen / CiA 402 / skin frames");
  cmd->callback([&run, opts] { run = [opts] { return runReplay(*opts); }; });
}

const CommandRegistrar kRegisterReplay(addReplayCommand);

}  // namespace
}  // namespace ramo::cli
