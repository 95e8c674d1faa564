// Records a firmware session on the simulated plant as a candump -l log, through the HAL's
// RecordingBus on every bus (both directions, " T"/" R" suffixes; one shared writer, so one
// chronological log with one time base): start-up, NMT, SDO configuration, the CiA 402
// enable sequence, Ready, and the first cycles of the approach. It wrote
// tests/data/firmware_session.log, which the contract test replays through the
// ramo-firmware command line (tests/contract/firmware.cmake):
//   ramo_record_firmware_session tests/data/firmware_session.log [cycles after Approach, default 250]
// Deterministic: the same build gives the same file.
#include <cstdio>
#include <string>

#include "firmware_rig.hpp"

int main(int argc, char** argv) {
  using ramo::firmware::SupervisorState;
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: ramo_record_firmware_session OUT.log [cycles after Approach]\n");
    return 2;
  }
  const std::string out = argv[1];
  const int after = argc == 3 ? std::stoi(argv[2]) : 250;
  if (after < 0) {
    std::fprintf(stderr, "ramo_record_firmware_session: the cycle count must be >= 0\n");
    return 2;
  }
  ramo::hal::CandumpWriter writer(out, std::size_t{1} << 20, true);
  if (!writer.isOpen()) {
    std::fprintf(stderr, "ramo_record_firmware_session: cannot write %s\n", out.c_str());
    return 2;
  }
  ramo::test::FirmwareRig rig({}, &writer);
  const int to_approach = rig.stepUntilState(SupervisorState::kApproach, 3000);
  if (rig.app->state() != SupervisorState::kApproach) {
    std::fprintf(stderr, "ramo_record_firmware_session: no Approach after %d cycles (%s)\n", to_approach,
                 ramo::firmware::toString(rig.app->state()));
    return 1;
  }
  for (int k = 0; k < after; ++k) rig.step();
  if (rig.app->faults() != 0u || writer.linesDropped() != 0u || !writer.flush()) {
    std::fprintf(stderr, "ramo_record_firmware_session: faults 0x%x, %llu lines dropped\n", rig.app->faults(),
                 static_cast<unsigned long long>(writer.linesDropped()));
    return 1;
  }
  std::printf("%s: %llu lines, Approach at cycle %d, %llu cycles\n", out.c_str(),
              static_cast<unsigned long long>(writer.linesWritten()), to_approach,
              static_cast<unsigned long long>(rig.app->cycles()));
  return 0;
}
