#pragma once
/// Loopback UDP perception feed (docs/firmware.md, "Perception over UDP"). A thread
/// (normal priority, never the cycle's) receives datagrams on 127.0.0.1:port, decodes
/// object poses and point-cloud frames (split into chunks), builds the cloud index and
/// publishes both into a PerceptionHandoff, stamped with the given clock's time on arrival.
///
/// Datagram, all little endian:
///   header (16 B): u32 magic 0x4F4D4152 ("RAMO"), u8 version 1, u8 type, u16 0,
///                  u32 sequence, u32 0
///   type 1, object pose (56 B): f64 x, y, z (m, robot base frame), f64 qw, qx, qy, qz
///   type 2, cloud chunk: u32 frame id, u32 chunk index, u32 chunk count, u32 n, then n
///                  points of f32 x, y, z (m, base frame); a frame is published when all
///                  its chunks arrived (chunks of another frame id restart the assembly)
/// Malformed datagrams are counted and dropped.

#include <atomic>
#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

#include "ramo/firmware/clock.hpp"
#include "ramo/firmware/perception.hpp"

namespace ramo::firmware {

namespace udp_format {
constexpr std::uint32_t kMagic = 0x4F4D4152u;
constexpr std::uint8_t kVersion = 1;
constexpr std::uint8_t kObjectPose = 1;
constexpr std::uint8_t kCloudChunk = 2;
constexpr std::size_t kHeaderBytes = 16;
constexpr std::size_t kPoseBytes = 56;
constexpr std::size_t kChunkHeaderBytes = 16;
constexpr std::size_t kMaxDatagram = 65507;
constexpr std::size_t kMaxChunkPoints = (kMaxDatagram - kHeaderBytes - kChunkHeaderBytes) / 12;
/// Encoders (for senders and tests).
std::vector<std::uint8_t> encodePose(const Pose& pose, std::uint32_t sequence);
std::vector<std::uint8_t> encodeCloudChunk(const Vec3* points, std::uint32_t n, std::uint32_t frame, std::uint32_t index,
                                           std::uint32_t count, std::uint32_t sequence);
}  // namespace udp_format

struct UdpStats {
  std::atomic<std::uint64_t> poses{0}, clouds{0}, malformed{0}, dropped_clouds{0};
};

/// `publish` callbacks receive decoded data on the receiver thread.
class UdpPerceptionReceiver {
 public:
  using PoseSink = void (*)(void* ctx, const Pose& pose, std::int64_t stamp_ns);
  using CloudSink = bool (*)(void* ctx, const Vec3* points, int n, std::int64_t stamp_ns);

  /// Binds 127.0.0.1:`port` (0: an ephemeral port, see port()); false with errno text on failure.
  bool open(std::uint16_t port, std::string& error);
  /// Starts the thread; `clock` must be safe to read from it (MonotonicClock).
  void start(Clock& clock, void* ctx, PoseSink pose, CloudSink cloud, std::size_t cloud_capacity);
  void stop();
  ~UdpPerceptionReceiver();
  [[nodiscard]] std::uint16_t port() const { return port_; }
  [[nodiscard]] const UdpStats& stats() const { return stats_; }
  /// Decodes one datagram (what the thread does; public for tests).
  void handle(const std::uint8_t* data, std::size_t n, std::int64_t stamp_ns);

 private:
  void loop();
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::thread thread_;
  std::atomic<bool> running_{false};
  Clock* clock_ = nullptr;
  void* ctx_ = nullptr;
  PoseSink pose_ = nullptr;
  CloudSink cloud_ = nullptr;
  std::vector<Vec3> assembly_;
  std::uint32_t frame_ = 0, chunks_seen_ = 0, chunk_count_ = 0;
  std::vector<bool> have_chunk_;
  UdpStats stats_;
};

/// Connects a receiver to a PerceptionHandoff.
template <int Capacity>
void startUdpPerception(UdpPerceptionReceiver& rx, Clock& clock, PerceptionHandoff<Capacity>& handoff) {
  rx.start(
      clock, &handoff,
      [](void* c, const Pose& p, std::int64_t t) { static_cast<PerceptionHandoff<Capacity>*>(c)->publishObject(p, t); },
      [](void* c, const Vec3* pts, int n, std::int64_t t) {
        return static_cast<PerceptionHandoff<Capacity>*>(c)->publishCloud(pts, n, t) == collision::CloudBuildStatus::kOk;
      },
      static_cast<std::size_t>(Capacity));
}

}  // namespace ramo::firmware
