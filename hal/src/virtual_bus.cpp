#include "ramo/hal/virtual_bus.hpp"

#include "ramo/hal/error_frame.hpp"

namespace ramo::hal {

VirtualBus::VirtualBus(VirtualMedium& medium, std::string name, std::size_t capacity)
    : medium_(medium), name_(std::move(name)), ring_(capacity) {}

SendResult VirtualBus::send(const CanFrame& frame) {
  if (state_ == BusState::kBusOff) {
    ++counters_.tx_rejected;
    return SendResult::kBusOff;
  }
  if (!isValid(frame) || frame.error()) {  // error frames are the controller's, not sendable
    ++counters_.tx_rejected;
    return SendResult::kInvalidFrame;
  }
  ++counters_.tx_frames;
  medium_.transmit(*this, frame);
  return SendResult::kOk;
}

ReceiveResult VirtualBus::receive(CanFrame& frame) {
  if (count_ == 0) return ReceiveResult::kEmpty;
  frame = ring_[head_];
  head_ = (head_ + 1) % ring_.size();
  --count_;
  ++counters_.rx_frames;
  return ReceiveResult::kOk;
}

void VirtualBus::deliver(const CanFrame& f) {
  if (state_ == BusState::kBusOff) return;
  if (count_ == ring_.size()) {
    ++counters_.rx_overflow;
    return;
  }
  ring_[(head_ + count_) % ring_.size()] = f;
  ++count_;
}

void VirtualBus::forceState(BusState s) {
  transitionBusState(state_, s, counters_);
  if (s == BusState::kBusOff) count_ = 0;  // a bus-off controller loses its receive FIFO
}

VirtualMedium::VirtualMedium(VirtualFaults faults, std::size_t rx_capacity, std::size_t delay_capacity)
    : faults_(faults), rng_(faults.seed), rx_capacity_(rx_capacity == 0 ? 1 : rx_capacity),
      delay_(delay_capacity == 0 ? 1 : delay_capacity) {}

VirtualBus& VirtualMedium::attach(std::string name) {
  nodes_.push_back(std::unique_ptr<VirtualBus>(new VirtualBus(*this, std::move(name), rx_capacity_)));
  return *nodes_.back();
}

void VirtualMedium::setFaults(const VirtualFaults& faults) {
  faults_ = faults;
  rng_.seed(faults.seed);
}

double VirtualMedium::uniform() {
  return static_cast<double>(rng_() >> 11) * 0x1.0p-53;  // [0, 1), the same on every platform
}

void VirtualMedium::fanOut(const VirtualBus* from, const CanFrame& f) {
  for (auto& node : nodes_) {
    if (node.get() != from) node->deliver(f);
  }
}

void VirtualMedium::transmit(const VirtualBus& from, const CanFrame& f) {
  ++stats_.sent;
  if (faults_.drop_rate > 0.0 && uniform() < faults_.drop_rate) {
    ++stats_.dropped;
    return;
  }
  CanFrame g = f;
  if (faults_.corrupt_rate > 0.0 && uniform() < faults_.corrupt_rate && g.len > 0 && !g.remote()) {
    const std::uint64_t bit = rng_() % (static_cast<std::uint64_t>(g.len) * 8u);
    g.data[bit / 8] = static_cast<std::uint8_t>(g.data[bit / 8] ^ (1u << (bit % 8)));
    ++stats_.corrupted;
  }
  if (faults_.delay_cycles == 0) {
    fanOut(&from, g);
    return;
  }
  if (delay_count_ == delay_.size()) {
    ++stats_.delay_overflow;
    return;
  }
  Delayed& d = delay_[(delay_head_ + delay_count_) % delay_.size()];
  d.due = cycle_ + faults_.delay_cycles;
  d.from = &from;
  d.frame = g;
  ++delay_count_;
}

void VirtualMedium::tick() {
  ++cycle_;
  while (delay_count_ > 0 && delay_[delay_head_].due <= cycle_) {
    const Delayed& d = delay_[delay_head_];
    fanOut(d.from, d.frame);
    delay_head_ = (delay_head_ + 1) % delay_.size();
    --delay_count_;
  }
}

}  // namespace ramo::hal
