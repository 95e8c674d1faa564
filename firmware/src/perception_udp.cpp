#include "ramo/firmware/perception_udp.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <Eigen/Geometry>

namespace ramo::firmware {

namespace {
template <class T>
T get(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // little-endian hosts only (x86-64, aarch64)
  return v;
}
template <class T>
void put(std::vector<std::uint8_t>& out, T v) {
  const auto* b = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), b, b + sizeof(T));
}
void header(std::vector<std::uint8_t>& out, std::uint8_t type, std::uint32_t sequence) {
  put<std::uint32_t>(out, udp_format::kMagic);
  put<std::uint8_t>(out, udp_format::kVersion);
  put<std::uint8_t>(out, type);
  put<std::uint16_t>(out, 0);
  put<std::uint32_t>(out, sequence);
  put<std::uint32_t>(out, 0);
}
}  // namespace

namespace udp_format {
std::vector<std::uint8_t> encodePose(const Pose& pose, std::uint32_t sequence) {
  std::vector<std::uint8_t> out;
  header(out, kObjectPose, sequence);
  const Eigen::Quaterniond q(pose.R);
  for (double v : {pose.p.x(), pose.p.y(), pose.p.z(), q.w(), q.x(), q.y(), q.z()}) put<double>(out, v);
  return out;
}
std::vector<std::uint8_t> encodeCloudChunk(const Vec3* points, std::uint32_t n, std::uint32_t frame, std::uint32_t index,
                                           std::uint32_t count, std::uint32_t sequence) {
  std::vector<std::uint8_t> out;
  header(out, kCloudChunk, sequence);
  for (std::uint32_t v : {frame, index, count, n}) put<std::uint32_t>(out, v);
  for (std::uint32_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) put<float>(out, static_cast<float>(points[i][k]));
  }
  return out;
}
}  // namespace udp_format

bool UdpPerceptionReceiver::open(std::uint16_t port, std::string& error) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) {
    error = std::string("socket: ") + std::strerror(errno);
    return false;
  }
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof(a)) != 0) {
    error = std::string("bind 127.0.0.1:") + std::to_string(port) + ": " + std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  socklen_t len = sizeof(a);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  return true;
}

void UdpPerceptionReceiver::start(Clock& clock, void* ctx, PoseSink pose, CloudSink cloud, std::size_t cloud_capacity) {
  clock_ = &clock;
  ctx_ = ctx;
  pose_ = pose;
  cloud_ = cloud;
  assembly_.reserve(cloud_capacity);
  running_ = true;
  thread_ = std::thread([this] { loop(); });
}

void UdpPerceptionReceiver::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

UdpPerceptionReceiver::~UdpPerceptionReceiver() {
  stop();
  if (fd_ >= 0) ::close(fd_);
}

void UdpPerceptionReceiver::loop() {
  std::vector<std::uint8_t> buf(udp_format::kMaxDatagram);
  while (running_.load()) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
    if (n <= 0) continue;
    handle(buf.data(), static_cast<std::size_t>(n), clock_->nowNs());
  }
}

void UdpPerceptionReceiver::handle(const std::uint8_t* d, std::size_t n, std::int64_t stamp_ns) {
  using namespace udp_format;
  if (n < kHeaderBytes || get<std::uint32_t>(d) != kMagic || d[4] != kVersion) {
    ++stats_.malformed;
    return;
  }
  const std::uint8_t type = d[5];
  const std::uint8_t* b = d + kHeaderBytes;
  const std::size_t len = n - kHeaderBytes;
  if (type == kObjectPose) {
    if (len != kPoseBytes) {
      ++stats_.malformed;
      return;
    }
    double v[7];
    for (int i = 0; i < 7; ++i) v[i] = get<double>(b + 8 * i);
    Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (!(q.norm() > 0.5 && q.norm() < 2.0)) {
      ++stats_.malformed;
      return;
    }
    Pose pose;
    pose.p = Vec3(v[0], v[1], v[2]);
    pose.R = q.normalized().toRotationMatrix();
    ++stats_.poses;
    if (pose_ != nullptr) pose_(ctx_, pose, stamp_ns);
    return;
  }
  if (type != kCloudChunk || len < kChunkHeaderBytes) {
    ++stats_.malformed;
    return;
  }
  const std::uint32_t frame = get<std::uint32_t>(b), index = get<std::uint32_t>(b + 4), count = get<std::uint32_t>(b + 8),
                      pts = get<std::uint32_t>(b + 12);
  if (count == 0 || index >= count || count > 4096 || len != kChunkHeaderBytes + 12u * pts) {
    ++stats_.malformed;
    return;
  }
  if (frame != frame_ || chunk_count_ != count || chunks_seen_ == 0) {
    if (chunks_seen_ != 0 && chunks_seen_ < chunk_count_) ++stats_.dropped_clouds;
    frame_ = frame;
    chunk_count_ = count;
    chunks_seen_ = 0;
    assembly_.clear();
    have_chunk_.assign(count, false);
  }
  if (have_chunk_[index]) return;
  if (assembly_.size() + pts > assembly_.capacity()) {
    ++stats_.dropped_clouds;
    chunks_seen_ = 0;
    return;
  }
  have_chunk_[index] = true;
  const std::uint8_t* p = b + kChunkHeaderBytes;
  for (std::uint32_t i = 0; i < pts; ++i) {
    assembly_.emplace_back(get<float>(p + 12 * i), get<float>(p + 12 * i + 4), get<float>(p + 12 * i + 8));
  }
  if (++chunks_seen_ == chunk_count_) {
    ++stats_.clouds;
    if (cloud_ != nullptr && !cloud_(ctx_, assembly_.data(), static_cast<int>(assembly_.size()), stamp_ns)) ++stats_.dropped_clouds;
    chunks_seen_ = 0;
    frame_ = frame + 1;  // a repeated chunk of this frame starts nothing new
  }
}

}  // namespace ramo::firmware
