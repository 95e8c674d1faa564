// The loopback UDP perception feed: decoding (pose, chunked cloud, malformed datagrams)
// and one round trip over a real 127.0.0.1 socket into a PerceptionHandoff.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <random>

#include "ramo/firmware/perception_udp.hpp"

namespace ramo::firmware {
namespace {

using Handoff = PerceptionHandoff<4096>;

std::vector<Vec3> randomPoints(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), u(rng));
  return p;
}

struct Sinks {
  Pose pose;
  int poses = 0, clouds = 0, points = 0;
};

void startSinks(UdpPerceptionReceiver& rx, Clock& clock, Sinks& s) {
  rx.start(
      clock, &s,
      [](void* c, const Pose& p, std::int64_t) {
        auto* k = static_cast<Sinks*>(c);
        k->pose = p;
        ++k->poses;
      },
      [](void* c, const Vec3*, int n, std::int64_t) {
        auto* k = static_cast<Sinks*>(c);
        ++k->clouds;
        k->points = n;
        return true;
      },
      4096);
  rx.stop();  // decode on this thread via handle()
}

TEST(FirmwareUdp, DecodesPosesAndChunkedCloudsAndRejectsMalformed) {
  UdpPerceptionReceiver rx;
  MonotonicClock clock;
  Sinks s;
  std::string error;
  ASSERT_TRUE(rx.open(0, error)) << error;
  startSinks(rx, clock, s);
  Pose p;
  p.p = Vec3(0.5, -0.1, 0.08);
  p.R = so3::rpy(0.1, -0.2, 0.3);
  std::vector<std::uint8_t> d = udp_format::encodePose(p, 1);
  rx.handle(d.data(), d.size(), 0);
  ASSERT_EQ(s.poses, 1);
  EXPECT_LT((s.pose.p - p.p).norm(), 1e-12);
  EXPECT_LT((s.pose.R - p.R).norm(), 1e-12);
  const std::vector<Vec3> pts = randomPoints(1000, 7);
  const std::vector<std::uint8_t> c0 = udp_format::encodeCloudChunk(pts.data(), 600, 5, 0, 2, 2);
  const std::vector<std::uint8_t> c1 = udp_format::encodeCloudChunk(pts.data() + 600, 400, 5, 1, 2, 3);
  rx.handle(c1.data(), c1.size(), 0);  // out of order
  EXPECT_EQ(s.clouds, 0);
  rx.handle(c0.data(), c0.size(), 0);
  EXPECT_EQ(s.clouds, 1);
  EXPECT_EQ(s.points, 1000);
  d[0] ^= 0xFF;  // bad magic
  rx.handle(d.data(), d.size(), 0);
  std::vector<std::uint8_t> shortc = c0;
  shortc.resize(shortc.size() - 4);  // length does not match n
  rx.handle(shortc.data(), shortc.size(), 0);
  EXPECT_EQ(rx.stats().malformed.load(), 2u);
  EXPECT_EQ(s.poses, 1);
  EXPECT_EQ(s.clouds, 1);
}

TEST(FirmwareUdp, LoopbackRoundTripIntoTheHandoff) {
  UdpPerceptionReceiver rx;
  MonotonicClock clock;
  Handoff handoff(1.0);
  std::string error;
  ASSERT_TRUE(rx.open(0, error)) << error;
  startUdpPerception(rx, clock, handoff);
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(rx.port());
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  Pose p;
  p.p = Vec3(0.3, 0.2, 0.1);
  const std::vector<Vec3> pts = randomPoints(300, 11);
  const std::vector<std::uint8_t> dp = udp_format::encodePose(p, 1);
  const std::vector<std::uint8_t> dc = udp_format::encodeCloudChunk(pts.data(), 300, 1, 0, 1, 2);
  // Waits for the receiver thread, bounded (not a timing assertion).
  bool got_pose = false, got_cloud = false;
  Pose seen;
  for (int k = 0; k < 200 && !(got_pose && got_cloud); ++k) {
    ::sendto(fd, dp.data(), dp.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof(a));
    ::sendto(fd, dc.data(), dc.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof(a));
    ::usleep(10000);
    got_pose = got_pose || handoff.object(clock.nowNs(), seen);
    got_cloud = got_cloud || handoff.cloud().size() == 300;
  }
  ::close(fd);
  rx.stop();
  EXPECT_TRUE(got_pose);
  EXPECT_TRUE(got_cloud);
  EXPECT_LT((seen.p - p.p).norm(), 1e-12);
}

}  // namespace
}  // namespace ramo::firmware
