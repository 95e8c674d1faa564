// ramo bench [SESSION_DIR] [--passes N | --cycles N] [--json] [--short] [--out DIR]
//            [--rerun SLOWEST.json [--repeats N]] [--scenario FILE] [--cpu-clock] [--no-rt] [--callgrind]
//            [--no-clock]
//
// Worst-case timing of the full firmware cycle (issue 11, docs/bench.md): a recorded session
// (default: scenario B with a 50 000-point cloud, recorded into OUT/session_B_suction_bin_50k
// on first use)
// is replayed through firmware::SessionReplay<D> with command capture off, pass after pass.
// Only Application::cycle() is timed, by its own per-part clock (FirmwareOptions::clock_ns ->
// Application::lastCycleTiming(), Controller Outputs::timing); SessionReplay::prepare() (the
// perception hand-off and the k-d tree build: the perception thread's work on the target) is
// not. Reports per component median, p99, p99.9 and max (us), the QP's largest iteration
// count, a histogram of the cycle time, the static footprint and the heap allocations made
// inside the timed cycles (a counting malloc, active only around cycle() on this thread).
// The slowest cycle is saved (DIR/slowest.json) and `--rerun` replays the session untimed up
// to it and times that one cycle alone, a few times.
// Exit codes: 0 ok, 2 bad input (no such session, bad slowest.json, ...).
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "ramo/alloc_count/alloc_count.hpp"
#include "ramo/config/file_check.hpp"
#include "ramo/config/deployment.hpp"
#include "ramo/config/error.hpp"
#include "ramo/firmware/rt_setup.hpp"
#include "ramo/plant/session_replay.hpp"
#include "ramo/sim/simulator.hpp"

#if defined(__has_include)
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define RAMO_BENCH_CALLGRIND 1
#endif
#endif
#ifndef RAMO_BENCH_CALLGRIND
#define RAMO_BENCH_CALLGRIND 0
#endif

// ---- allocation counting -----------------------------------------------------------------
// The heap allocations inside the timed cycles are counted by ramo::alloc_count
// (host-sim/alloc_count, the same counting allocator as the allocation tests): a Scope lives
// around each cycle() on the bench thread only. Linking it gives every `ramo` subcommand the
// counting malloc/operator new, inert (one relaxed atomic load per allocation) until a Scope
// exists, i.e. until bench's timed cycles; alloc_count.cpp says why no other split. Before a
// run, alloc_count::hookWorks() checks that C and C++ allocations are seen. Under ASan the
// count comes from the sanitizer's malloc hook; under TSan it is not available and the bench
// says so (tests/alloc/session_replay_alloc_test.cpp is the proof that does not depend on
// this bench).

namespace ramo::cli {
namespace {

namespace fs = std::filesystem;
using firmware::CycleTiming;
using firmware::SessionManifest;
using firmware::SessionReplay;
using firmware::SessionReplayOptions;
using firmware::SupervisorState;
using nlohmann::json;

// ---- clocks ----------------------------------------------------------------------------------

std::int64_t wallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
// CPU time of this thread: immune to preemption by other processes (not to cache pollution).
std::int64_t threadCpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

struct BenchOptions {
  std::string session, out = "out/bench", rerun, scenario;
  int passes = 0;
  std::uint64_t cycles = 0;
  int repeats = 5;
  bool json = false, short_run = false, cpu_clock = false, no_rt = false, callgrind = false, no_clock = false;
};

// ---- samples and statistics ------------------------------------------------------------------

/// One timed cycle, ns.
struct Sample {
  std::int64_t decode = 0, supervisor = 0, controller = 0, warm_up = 0, encode = 0, total = 0;
  ramo::StepTiming step;
  int qp_iterations = 0;
  bool stepped = false;
  std::uint32_t pass = 0;
  std::uint64_t cycle = 0;
  SupervisorState state = SupervisorState::kBoot;
};

Sample sampleOf(const CycleTiming& t, int iterations, std::uint32_t pass, std::uint64_t cycle, SupervisorState state) {
  Sample s;
  s.decode = t.decode;
  s.supervisor = t.supervisor;
  s.controller = t.controller;
  s.warm_up = t.warm_up;
  s.encode = t.encode;
  s.total = t.total;
  s.step = t.step;
  s.stepped = t.stepped;
  s.qp_iterations = t.stepped ? iterations : 0;
  s.pass = pass;
  s.cycle = cycle;
  s.state = state;
  return s;
}

struct Stats {
  std::size_t n = 0;
  double median = 0.0, p99 = 0.0, p999 = 0.0, max = 0.0, mean = 0.0;  // us
};

/// Nearest-rank percentiles of `v` (ns) in us.
Stats statsOf(std::vector<std::int64_t> v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const auto rank = [&](double p) {
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return 1e-3 * static_cast<double>(v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)]);
  };
  s.median = rank(0.5);
  s.p99 = rank(0.99);
  s.p999 = rank(0.999);
  s.max = 1e-3 * static_cast<double>(v.back());
  double sum = 0.0;
  for (std::int64_t x : v) sum += static_cast<double>(x);
  s.mean = 1e-3 * sum / static_cast<double>(v.size());
  return s;
}

json statsJson(const Stats& s) {
  return json{{"median_us", s.median}, {"p99_us", s.p99}, {"p999_us", s.p999}, {"max_us", s.max}, {"mean_us", s.mean},
              {"cycles", s.n}};
}

/// The components of the issue, in report order: name, accessor, controller-step cycles only.
struct Component {
  const char* name;
  std::int64_t (*get)(const Sample&);
  bool step_only;
};
const std::array<Component, 11> kComponents = {{
    {"decode", [](const Sample& s) { return s.decode; }, false},
    {"kinematics", [](const Sample& s) { return s.step.kinematics; }, true},
    {"manifold", [](const Sample& s) { return s.step.manifold; }, true},
    {"trajectory", [](const Sample& s) { return s.step.trajectory; }, true},
    {"distances", [](const Sample& s) { return s.step.distances; }, true},
    {"qp_build", [](const Sample& s) { return s.step.qp_build; }, true},
    {"qp_solve", [](const Sample& s) { return s.step.qp_solve; }, true},
    {"controller", [](const Sample& s) { return s.controller; }, true},
    {"supervisor", [](const Sample& s) { return s.supervisor; }, false},
    {"encode", [](const Sample& s) { return s.encode; }, false},
    {"total", [](const Sample& s) { return s.total; }, false},
}};

Stats componentStats(const std::vector<Sample>& samples, const Component& c) {
  std::vector<std::int64_t> v;
  v.reserve(samples.size());
  for (const Sample& s : samples) {
    if (!c.step_only || s.stepped) v.push_back(c.get(s));
  }
  return statsOf(std::move(v));
}

json sampleJson(const Sample& s) {
  json j{{"pass", s.pass},
         {"cycle", s.cycle},
         {"state", firmware::toString(s.state)},
         {"stepped", s.stepped},
         {"qp_iterations", s.qp_iterations}};
  for (const Component& c : kComponents) j[std::string(c.name) + "_us"] = 1e-3 * static_cast<double>(c.get(s));
  j["warm_up_us"] = 1e-3 * static_cast<double>(s.warm_up);
  return j;
}

// ---- histogram -------------------------------------------------------------------------------

constexpr std::array<double, 18> kEdgesUs = {0, 5, 10, 15, 20, 25, 30, 40, 50, 60, 80, 100, 150, 200, 300, 500, 1000, 1e300};

std::vector<std::uint64_t> histogram(const std::vector<Sample>& samples) {
  std::vector<std::uint64_t> h(kEdgesUs.size() - 1, 0);
  for (const Sample& s : samples) {
    const double us = 1e-3 * static_cast<double>(s.total);
    for (std::size_t b = 0; b + 1 < kEdgesUs.size(); ++b) {
      if (us < kEdgesUs[b + 1]) {
        ++h[b];
        break;
      }
    }
  }
  return h;
}

void printHistogram(const std::vector<std::uint64_t>& h, std::ostream& os) {
  os << "cycle time histogram (total, us; bar length ~ log10(count)):\n";
  std::size_t last = 0;
  for (std::size_t b = 0; b < h.size(); ++b) {
    if (h[b] > 0) last = b;
  }
  char line[160];
  for (std::size_t b = 0; b <= last; ++b) {
    const int bar = h[b] == 0 ? 0 : 1 + static_cast<int>(std::floor(8.0 * std::log10(static_cast<double>(h[b]))));
    if (b + 2 == kEdgesUs.size()) {
      std::snprintf(line, sizeof line, "  [%5.0f,  inf) %8llu ", kEdgesUs[b], static_cast<unsigned long long>(h[b]));
    } else {
      std::snprintf(line, sizeof line, "  [%5.0f,%5.0f) %8llu ", kEdgesUs[b], kEdgesUs[b + 1],
                    static_cast<unsigned long long>(h[b]));
    }
    os << line << std::string(static_cast<std::size_t>(bar), '#') << "\n";
  }
}

json histogramJson(const std::vector<std::uint64_t>& h) {
  json a = json::array();
  for (std::size_t b = 0; b < h.size(); ++b) {
    json e{{"from_us", kEdgesUs[b]}, {"count", h[b]}};
    if (b + 2 < kEdgesUs.size()) e["to_us"] = kEdgesUs[b + 1];
    a.push_back(e);
  }
  return a;
}

// ---- static footprint ------------------------------------------------------------------------

/// Storage of one CloudIndex<C>: the object, C points and the complete tree's boxes (the
/// formula of cloud_index.hpp's private kMaxNodes: depth until a leaf holds <= kLeafSize).
template <int C>
std::size_t cloudIndexBytes() {
  using Index = collision::CloudIndex<C>;
  int d = 0;
  while ((C + (1 << d) - 1) / (1 << d) > Index::kLeafSize) ++d;
  const std::size_t nodes = (std::size_t{2} << d) - 1;
  return sizeof(Index) + static_cast<std::size_t>(C) * sizeof(Vec3) + nodes * 2 * sizeof(Vec3);
}

template <class D>
json footprint() {
  using App = firmware::Application<D>;
  using Ctl = Controller<D>;
  const std::size_t cloud = cloudIndexBytes<D::kCloudCapacity>();
  const std::size_t handoff = sizeof(typename App::Perception) + sizeof(typename App::Perception::Exchange) + 3 * cloud;
  json j;
  j["application_bytes"] = sizeof(App);
  j["controller_bytes"] = sizeof(Ctl);
  j["qp_problem_bytes"] = sizeof(typename Ctl::Problem);
  j["qp_solver_bytes"] = sizeof(typename Ctl::Solver);
  j["qp_builder_bytes"] = sizeof(typename Ctl::Builder);
  j["controller_inputs_bytes"] = sizeof(typename Ctl::Inputs);
  j["controller_outputs_bytes"] = sizeof(typename Ctl::Outputs);
  j["task_bytes"] = sizeof(config::Task<D>);
  j["cloud_index_bytes"] = cloud;
  j["cloud_capacity_points"] = D::kCloudCapacity;
  j["perception_handoff_bytes"] = handoff;
  // Application holds the controller, the task and the hand-off by pointer (allocated once
  // at start-up); it holds two Outputs (the step's and the discarded warm-up's) and Inputs.
  j["total_bytes"] = sizeof(App) + sizeof(Ctl) + sizeof(config::Task<D>) + handoff;
  return j;
}

void printFootprint(const json& f, std::ostream& os) {
  const auto kb = [&](const char* k) {
    char b[32];
    std::snprintf(b, sizeof b, "%10.1f KiB", static_cast<double>(f[k].get<std::size_t>()) / 1024.0);
    return std::string(b);
  };
  os << "static memory (fixed at compile time, allocated once at start-up; none per cycle):\n"
     << "  Application<D>            " << kb("application_bytes") << "  (Inputs + Outputs x2 inside)\n"
     << "  Controller<D>             " << kb("controller_bytes") << "\n"
     << "    of which QP problem     " << kb("qp_problem_bytes") << "\n"
     << "    of which QP solver      " << kb("qp_solver_bytes") << "\n"
     << "    of which QP builder     " << kb("qp_builder_bytes") << "\n"
     << "  config::Task<D>           " << kb("task_bytes") << "\n"
     << "  CloudIndex<" << f["cloud_capacity_points"].get<int>() << ">       " << kb("cloud_index_bytes")
     << "  (points + tree boxes)\n"
     << "  perception hand-off       " << kb("perception_handoff_bytes") << "  (3 cloud indices, triple buffer)\n"
     << "  total                     " << kb("total_bytes") << "\n";
}

// ---- real-time set-up --------------------------------------------------------------------------

struct RtState {
  bool memory_locked = false, fifo_available = false;
  int policy = SCHED_OTHER;  ///< the thread's own policy and priority (e.g. from chrt), restored after each pass
  sched_param param{};
  std::vector<std::string> warnings;
};

/// mlockall + stack prefault (rt_setup.cpp, as the firmware), and whether SCHED_FIFO can be
/// had (probed, then back to the thread's own policy: FIFO is held only around the cycle
/// loops, see fifo(); under `chrt -f 80` the whole run stays SCHED_FIFO).
RtState setUpRt(bool enable) {
  RtState r;
  if (!enable) return r;
  firmware::RtOptions o;
  o.priority = 0;
  const firmware::RtReport rep = firmware::setUpRealTime(o);
  r.memory_locked = rep.memory_locked;
  r.warnings = rep.warnings;
  static_cast<void>(pthread_getschedparam(pthread_self(), &r.policy, &r.param));
  sched_param p{};
  p.sched_priority = 80;
  if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0) {
    r.fifo_available = true;
    static_cast<void>(setpriority(PRIO_PROCESS, 0, -20));  // this thread, for its SCHED_OTHER phases
    static_cast<void>(pthread_setschedparam(pthread_self(), r.policy, &r.param));
  } else {
    r.warnings.push_back("SCHED_FIFO refused (no CAP_SYS_NICE / rtprio limit): timed as SCHED_OTHER");
  }
  return r;
}

/// A FIFO thread that runs on for more than the kernel's RT budget (sched_rt_runtime_us,
/// 0.95 s of every 1 s) is throttled for the rest of the period (50-65 ms stalls seen here):
/// loading a session is ~2 s of CPU and a pass ~1.7 s (mostly the untimed k-d tree builds).
/// So loading runs SCHED_OTHER (even under chrt; nice -20 when permitted) and the pass loop,
/// SCHED_FIFO, rests 60 ms after every 0.4 s, between cycles, never inside one. (Running
/// prepare() SCHED_OTHER instead lets other processes in between the cycles: medians up 50%
/// on a busy machine.)
constexpr std::int64_t kRunBeforeRestNs = 400000000, kRestNs = 60000000;
void rest() {
  timespec ts{0, static_cast<long>(kRestNs)};
  static_cast<void>(nanosleep(&ts, nullptr));
}

void other(const RtState& rt) {
  if (!rt.fifo_available) return;
  sched_param p{};
  p.sched_priority = 0;
  static_cast<void>(pthread_setschedparam(pthread_self(), SCHED_OTHER, &p));
}

void fifo(const RtState& rt, bool on) {
  if (!rt.fifo_available) return;
  if (on) {
    sched_param p{};
    p.sched_priority = 80;
    static_cast<void>(pthread_setschedparam(pthread_self(), SCHED_FIFO, &p));
  } else {
    static_cast<void>(pthread_setschedparam(pthread_self(), rt.policy, &rt.param));
  }
}

// ---- finding the default session -------------------------------------------------------------

constexpr const char* kDefaultScenario = "config/scenarios/B_suction_bin_50k.yaml";

/// kDefaultScenario looked up from the working directory and from the executable's directory
/// upwards (the CLI is run from the repository or from its build tree).
std::optional<std::string> findDefaultScenario() {
  std::vector<fs::path> starts;
  std::error_code ec;
  starts.push_back(fs::current_path(ec));
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) starts.push_back(exe.parent_path());
  for (fs::path p : starts) {
    for (int up = 0; up < 8 && !p.empty(); ++up) {
      const fs::path f = p / kDefaultScenario;
      if (fs::is_regular_file(f, ec)) return f.lexically_normal().string();
      if (p == p.parent_path()) break;
      p = p.parent_path();
    }
  }
  return std::nullopt;
}

// ---- the timed run ---------------------------------------------------------------------------

struct RunResult {
  std::vector<Sample> samples;
  std::vector<std::uint64_t> qp_iterations_per_pass;
  std::vector<std::uint64_t> command_hash_per_pass;
  std::vector<std::uint64_t> cycles_per_pass;
  std::uint64_t controller_steps = 0;
  int cloud_points = 0;
  long allocations = 0;
  double load_s = 0.0, prepare_s = 0.0, cycles_s = 0.0;
};

std::uint64_t sessionCyclesForPass(std::uint64_t session_cycles, std::uint64_t want_total, std::uint64_t done) {
  if (want_total == 0) return session_cycles;
  return std::min(session_cycles, want_total - done);
}

template <class D>
RunResult timedRun(const SessionManifest& m, int passes, std::uint64_t want_cycles, std::int64_t (*clock)(),
                   const RtState& rt, bool callgrind) {
  RunResult r;
  const std::uint64_t planned = want_cycles != 0 ? want_cycles : m.cycles * static_cast<std::uint64_t>(passes);
  r.samples.reserve(static_cast<std::size_t>(planned));
  std::uint64_t done = 0;
  for (int pass = 0; pass < passes && (want_cycles == 0 || done < want_cycles); ++pass) {
    SessionReplayOptions o;
    o.capture = false;
    o.clock_ns = clock;
    o.max_cycles = sessionCyclesForPass(m.cycles, want_cycles, done);
    const std::int64_t l0 = wallNs();
    other(rt);
    SessionReplay<D> replay(m, o);
    r.load_s += 1e-9 * static_cast<double>(wallNs() - l0);
    firmware::Application<D>& app = replay.app();
    std::int64_t prepare_ns = 0, cycle_ns = 0;
    fifo(rt, true);
    std::int64_t running_since = wallNs();
    while (replay.more()) {
      if (rt.fifo_available && wallNs() - running_since > kRunBeforeRestNs) {
        rest();
        running_since = wallNs();
      }
      const std::int64_t p0 = wallNs();
      replay.prepare();
      const std::int64_t p1 = wallNs();
      {
        const alloc_count::Scope counting;  // its own few instructions outside callgrind's window
#if RAMO_BENCH_CALLGRIND
        if (callgrind) CALLGRIND_TOGGLE_COLLECT;
#endif
        replay.cycle();
#if RAMO_BENCH_CALLGRIND
        if (callgrind) CALLGRIND_TOGGLE_COLLECT;
#endif
        r.allocations += counting.allocations();
      }
      const std::int64_t p2 = wallNs();
      prepare_ns += p1 - p0;
      cycle_ns += p2 - p1;
      r.samples.push_back(sampleOf(app.lastCycleTiming(), app.controllerOutputs().qp_iterations,
                                   static_cast<std::uint32_t>(pass), app.cycles() - 1, app.state()));
    }
    fifo(rt, false);
    (void)callgrind;
    r.prepare_s += 1e-9 * static_cast<double>(prepare_ns);
    r.cycles_s += 1e-9 * static_cast<double>(cycle_ns);
    done += replay.cyclesRun();
    r.cycles_per_pass.push_back(replay.cyclesRun());
    r.controller_steps += replay.controllerSteps();
    r.qp_iterations_per_pass.push_back(replay.qpIterationsTotal());
    r.command_hash_per_pass.push_back(firmware::commandHash(app));
    r.cloud_points = std::max(r.cloud_points, app.perception().cloud().size());
  }
  return r;
}

template <class D>
int bench(const BenchOptions& o, const SessionManifest& m, double record_s, std::int64_t t_start) {
  const std::uint64_t session_cycles = m.cycles;
  if (session_cycles == 0) {
    std::cerr << "ramo bench: the session " << m.dir << " has no cycles\n";
    return kExitBadInput;
  }
  int passes = o.passes;
  std::uint64_t want = o.cycles;
  if (o.callgrind || o.no_clock) {
    if (passes == 0 && want == 0) passes = 1;
  } else if (o.short_run) {
    if (passes == 0 && want == 0) passes = 1;
  } else if (passes == 0 && want == 0) {
    passes = 8;  // 8 x ~7 550 cycles of scenario B: >= 60 000
  }
  if (want != 0) passes = static_cast<int>((want + session_cycles - 1) / session_cycles);

  const bool use_clock = !o.callgrind && !o.no_clock;
  std::int64_t (*clock)() = use_clock ? (o.cpu_clock ? &threadCpuNs : &wallNs) : nullptr;
  const RtState rt = setUpRt(!o.no_rt && !o.callgrind);
  const bool hook = alloc_count::hookWorks();
  const RunResult r = timedRun<D>(m, passes, want, clock, rt, o.callgrind);
  const std::vector<Sample>& s = r.samples;
  if (s.empty()) {
    std::cerr << "ramo bench: no cycle ran\n";
    return kExitBadInput;
  }

  // Slowest cycle (by total), the largest QP iteration count, the warm-up cycles.
  std::size_t slowest = 0, most_iter = 0;
  std::vector<std::int64_t> warm, without_warm;
  without_warm.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i].total > s[slowest].total) slowest = i;
    if (s[i].qp_iterations > s[most_iter].qp_iterations) most_iter = i;
    if (s[i].warm_up > 0) {
      warm.push_back(s[i].total);
    } else {
      without_warm.push_back(s[i].total);
    }
  }
  bool passes_equal = true;
  for (std::size_t p = 1; p < r.qp_iterations_per_pass.size(); ++p) {
    if (r.cycles_per_pass[p] != r.cycles_per_pass[0]) continue;  // a shortened last pass
    passes_equal = passes_equal && r.qp_iterations_per_pass[p] == r.qp_iterations_per_pass[0] &&
                   r.command_hash_per_pass[p] == r.command_hash_per_pass[0];
  }
  const std::vector<std::uint64_t> hist = histogram(s);
  const json fp = footprint<D>();

  // The slowest cycle, for --rerun.
  std::string slowest_path;
  if (!o.callgrind) {
    std::error_code ec;
    fs::create_directories(o.out, ec);
    slowest_path = (fs::path(o.out) / "slowest.json").string();
    json sj = sampleJson(s[slowest]);
    sj["session"] = fs::absolute(m.dir).lexically_normal().string();
    sj["clock"] = o.cpu_clock ? "thread_cpu" : "steady";
    std::ofstream f(slowest_path);
    f << sj.dump(2) << "\n";
    if (!f) {
      std::cerr << "ramo bench: cannot write " << slowest_path << "\n";
      return kExitBadInput;
    }
  }
  const double wall_s = 1e-9 * static_cast<double>(wallNs() - t_start);

  json j;
  j["total"] = statsJson(componentStats(s, kComponents.back()));
  j["components"] = json::object();
  for (std::size_t c = 0; c + 1 < kComponents.size(); ++c) j["components"][kComponents[c].name] = statsJson(componentStats(s, kComponents[c]));
  j["qp_iterations_max"] = s[most_iter].qp_iterations;
  j["cycles"] = s.size();
  j["controller_steps"] = r.controller_steps;
  j["passes"] = r.cycles_per_pass.size();
  j["session"] = m.dir;
  j["session_name"] = m.name;
  j["session_cycles"] = session_cycles;
  j["cloud_points"] = r.cloud_points;
  j["clock"] = !use_clock ? "none" : (o.cpu_clock ? "thread_cpu" : "steady");
  j["memory_locked"] = rt.memory_locked;
  j["sched_fifo"] = rt.fifo_available;
  j["allocations"] = hook ? json(r.allocations) : json(nullptr);
  j["allocations_counted"] = hook;
  j["qp_iterations_total_per_pass"] = r.qp_iterations_per_pass;
  j["passes_identical"] = passes_equal;
  j["warm_up_cycles"] = statsJson(statsOf(warm));
  j["total_without_warm_up"] = statsJson(statsOf(without_warm));
  j["slowest"] = sampleJson(s[slowest]);
  j["slowest_file"] = slowest_path;
  j["histogram"] = histogramJson(hist);
  j["footprint"] = fp;
  j["wall_s"] = wall_s;
  j["record_s"] = record_s;
  j["load_s"] = r.load_s;
  j["prepare_s"] = r.prepare_s;
  j["cycles_s"] = r.cycles_s;
  j["peak_rss_kib"] = [] {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
  }();

  if (o.json) {
    std::cout << j.dump() << "\n";
  } else {
    std::ostream& os = std::cout;
    char line[256];
    os << "ramo bench: session " << m.dir << " (" << m.name << ", " << session_cycles << " cycles), "
       << r.cycles_per_pass.size() << " pass(es), " << s.size() << " cycles timed, cloud " << r.cloud_points
       << " points\n";
    os << "real time: memory locked " << (rt.memory_locked ? "yes" : "no") << ", SCHED_FIFO 80 "
       << (rt.fifo_available ? "yes" : "no") << "; clock " << j["clock"].get<std::string>() << "\n";
    for (const std::string& w : rt.warnings) os << "  warning: " << w << "\n";
    if (o.callgrind) os << "callgrind: collection toggled around each cycle(); the per-part clock is off\n";
    os << "component        cycles   median      p99    p99.9      max   (us)\n";
    for (const Component& c : kComponents) {
      const Stats st = componentStats(s, c);
      std::snprintf(line, sizeof line, "%-12s %10zu %8.2f %8.2f %8.2f %8.2f%s\n", c.name, st.n, st.median, st.p99, st.p999,
                    st.max, c.step_only ? "   (cycles with a controller step)" : "");
      os << line;
    }
    const Stats w = statsOf(warm);
    const Stats nw = statsOf(without_warm);
    std::snprintf(line, sizeof line,
                  "warm-up cycles (Ready -> Approach: a discarded step + 2 start(), one per pass): %zu, max %.2f us "
                  "(in total); without them: max %.2f us\n",
                  w.n, w.max, nw.max);
    os << line;
    os << "QP iterations: max " << s[most_iter].qp_iterations << " (pass " << s[most_iter].pass << ", cycle "
       << s[most_iter].cycle << "); total per pass";
    for (std::uint64_t it : r.qp_iterations_per_pass) os << " " << it;
    os << (passes_equal ? " (passes identical)" : " (PASSES DIFFER)") << "\n";
    printHistogram(hist, os);
    if (hook) {
      os << "heap allocations inside the timed cycles: " << r.allocations << " (counting malloc, self-test passed)\n";
    } else {
      os << "heap allocations inside the timed cycles: not counted in this build (sanitizer); "
            "test_alloc_session_replay is the proof\n";
    }
    printFootprint(fp, os);
    const Sample& sl = s[slowest];
    std::snprintf(line, sizeof line, "slowest cycle: pass %u, cycle %llu (%s), total %.2f us, controller %.2f us, QP %d iterations\n",
                  sl.pass, static_cast<unsigned long long>(sl.cycle), firmware::toString(sl.state),
                  1e-3 * static_cast<double>(sl.total), 1e-3 * static_cast<double>(sl.controller), sl.qp_iterations);
    os << line;
    if (!slowest_path.empty()) os << "  saved to " << slowest_path << " (ramo bench --rerun " << slowest_path << ")\n";
    std::snprintf(line, sizeof line,
                  "wall %.2f s: recording %.2f s, loading %.2f s, perception hand-off (untimed) %.2f s, cycles %.2f s; "
                  "peak RSS %.0f MiB\n",
                  wall_s, record_s, r.load_s, r.prepare_s, r.cycles_s,
                  static_cast<double>(j["peak_rss_kib"].get<long>()) / 1024.0);
    os << line;
  }
  return kExitOk;
}

// ---- --rerun -----------------------------------------------------------------------------------

template <class D>
int rerun(const BenchOptions& o, const SessionManifest& m, std::uint64_t target, const json& saved) {
  if (target >= m.cycles) {
    std::cerr << "ramo bench: " << o.rerun << ": cycle " << target << " is beyond the session's " << m.cycles
              << " cycles\n";
    return kExitBadInput;
  }
  const std::string clock_name = saved.value("clock", std::string("steady"));
  std::int64_t (*clock)() = o.cpu_clock || clock_name == "thread_cpu" ? &threadCpuNs : &wallNs;
  const RtState rt = setUpRt(!o.no_rt);
  const int repeats = std::max(1, o.repeats);
  std::vector<Sample> runs;
  for (int k = 0; k < repeats; ++k) {
    SessionReplayOptions ro;
    ro.capture = false;
    ro.clock_ns = clock;
    ro.max_cycles = target + 1;
    other(rt);
    SessionReplay<D> replay(m, ro);
    // Untimed up to the cycle (its own timing is discarded) ...
    while (replay.cyclesRun() < target) {
      replay.prepare();
      replay.cycle();
    }
    // ... then that one cycle alone.
    replay.prepare();
    fifo(rt, true);
    replay.cycle();
    fifo(rt, false);
    const auto& app = replay.app();
    runs.push_back(sampleOf(app.lastCycleTiming(), app.controllerOutputs().qp_iterations, 0, app.cycles() - 1, app.state()));
  }
  json j;
  j["session"] = m.dir;
  j["cycle"] = target;
  j["repeats"] = repeats;
  j["state"] = firmware::toString(runs.front().state);
  j["qp_iterations"] = runs.front().qp_iterations;
  const int saved_iter = saved.value("qp_iterations", -1);
  j["qp_iterations_recorded"] = saved_iter;
  j["same_cycle"] = saved_iter < 0 || saved_iter == runs.front().qp_iterations;
  j["components"] = json::object();
  for (const Component& c : kComponents) {
    std::vector<std::int64_t> v;
    for (const Sample& s : runs) v.push_back(c.get(s));
    const Stats st = statsOf(v);
    j["components"][c.name] = json{{"median_us", st.median}, {"max_us", st.max}};
  }
  j["recorded"] = saved;
  j["memory_locked"] = rt.memory_locked;
  j["sched_fifo"] = rt.fifo_available;
  if (o.json) {
    std::cout << j.dump() << "\n";
    return kExitOk;
  }
  char line[200];
  std::cout << "ramo bench --rerun: session " << m.dir << ", cycle " << target << " (" << j["state"].get<std::string>()
            << "), run alone " << repeats << " times after an untimed replay up to it\n";
  std::cout << "component    median(us)   max(us)   recorded(us)\n";
  for (const Component& c : kComponents) {
    const std::string key = std::string(c.name) + "_us";
    std::snprintf(line, sizeof line, "%-12s %10.2f %9.2f %12.2f\n", c.name, j["components"][c.name]["median_us"].get<double>(),
                  j["components"][c.name]["max_us"].get<double>(), saved.value(key, 0.0));
    std::cout << line;
  }
  std::cout << "QP iterations " << runs.front().qp_iterations << " (recorded " << saved_iter << ")"
            << (j["same_cycle"].get<bool>() ? "" : "  MISMATCH: not the recorded cycle's work") << "\n";
  return kExitOk;
}

// ---- entry -------------------------------------------------------------------------------------

int runBench(const BenchOptions& o) {
  const std::int64_t t_start = wallNs();
  if (!o.rerun.empty()) {
    config::requireInputFile(o.rerun, "--rerun");  // a FIFO or directory: exit 2, no hang
    std::ifstream f(o.rerun);
    if (!f) {
      std::cerr << "ramo bench: cannot read " << o.rerun << "\n";
      return kExitBadInput;
    }
    json saved;
    try {
      f >> saved;
    } catch (const json::exception& e) {
      std::cerr << "ramo bench: " << o.rerun << ": not valid JSON: " << e.what() << "\n";
      return kExitBadInput;
    }
    if (!saved.is_object() || !saved.contains("session") || !saved["session"].is_string() || !saved.contains("cycle") ||
        !saved["cycle"].is_number_unsigned()) {
      std::cerr << "ramo bench: " << o.rerun
                << ": expected an object with \"session\" (string) and \"cycle\" (unsigned) as written by ramo bench\n";
      return kExitBadInput;
    }
    const std::string dir = o.session.empty() ? saved["session"].get<std::string>() : o.session;
    if (!fs::is_directory(dir)) {
      std::cerr << "ramo bench: " << o.rerun << ": session directory " << dir << " does not exist\n";
      return kExitBadInput;
    }
    const SessionManifest m = firmware::loadSessionManifest(dir);
    const auto target = saved["cycle"].get<std::uint64_t>();
    return config::withDeployment(firmware::sessionDeployment(m), [&](auto dims) {
      return rerun<typename decltype(dims)::type>(o, m, target, saved);
    });
  }

  std::string dir = o.session;
  double record_s = 0.0;
  if (dir.empty()) {
    // OUT/session_<scenario file stem>: recorded on first use, reused after.
    const std::string stem = fs::path(o.scenario.empty() ? std::string(kDefaultScenario) : o.scenario).stem().string();
    dir = (fs::path(o.out) / ("session_" + stem)).string();
    if (!fs::is_regular_file(fs::path(dir) / "session.yaml")) {
      std::string scenario = o.scenario;
      if (scenario.empty()) {
        const std::optional<std::string> found = findDefaultScenario();
        if (!found) {
          std::cerr << "ramo bench: no session given and " << kDefaultScenario
                    << " not found from the working directory or the executable (pass SESSION_DIR or --scenario)\n";
          return kExitBadInput;
        }
        scenario = *found;
      }
      if (!o.json) std::cout << "ramo bench: recording the default session from " << scenario << " into " << dir << " ...\n";
      const std::int64_t r0 = wallNs();
      sim::SimOptions so;
      so.out_dir = dir;
      so.record = true;
      const sim::SimResult res = sim::runScenarioFile(scenario, so);
      record_s = 1e-9 * static_cast<double>(wallNs() - r0);
      // Keep the session (and metrics.json), drop the simulator's other outputs.
      for (const char* f : {"bus.log", "signals.csv", "report.html", "report_data.json"}) {
        std::error_code ec;
        fs::remove(fs::path(dir) / f, ec);
      }
      if (!res.expected_met) {
        std::cerr << "ramo bench: warning: the recording run of " << scenario << " missed its expected outcome\n";
      }
    }
  } else if (!fs::is_directory(dir)) {
    std::cerr << "ramo bench: session directory " << dir << " does not exist\n";
    return kExitBadInput;
  }
  const SessionManifest m = firmware::loadSessionManifest(dir);
  return config::withDeployment(firmware::sessionDeployment(m), [&](auto dims) {
    return bench<typename decltype(dims)::type>(o, m, record_s, t_start);
  });
}

void addBenchCommand(CLI::App& app, Runner& run) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "worst-case timing of the firmware cycle on a recorded session (docs/bench.md)");
  cmd->add_option("session", opts->session,
                  "session directory (default: OUT/session_B_suction_bin_50k, recorded from config/scenarios/B_suction_bin_50k.yaml when missing)");
  auto* passes = cmd->add_option("--passes", opts->passes, "replays of the session (default 8; --short: 1)")->check(CLI::Range(1, 100000));
  cmd->add_option("--cycles", opts->cycles, "cycles to time (passes as needed, the last one cut short)")
      ->check(CLI::PositiveNumber)
      ->excludes(passes);
  cmd->add_flag("--json", opts->json, "print the figures as JSON");
  cmd->add_flag("--short", opts->short_run, "one pass (seconds; CI)");
  cmd->add_option("--out", opts->out, "where slowest.json and the default session go (default out/bench)");
  cmd->add_option("--rerun", opts->rerun, "re-run the cycle saved in SLOWEST.json alone, timed");
  cmd->add_option("--repeats", opts->repeats, "--rerun: replays of the session (median of that cycle; default 5)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--scenario", opts->scenario,
                  "without SESSION_DIR: the scenario to record the session from (into OUT/session_<file stem>)");
  cmd->add_flag("--cpu-clock", opts->cpu_clock, "time with the thread's CPU clock (ignores preemption) instead of steady_clock");
  cmd->add_flag("--no-rt", opts->no_rt, "no mlockall / SCHED_FIFO");
  cmd->add_flag("--callgrind", opts->callgrind,
                "for scripts/callgrind-bench.sh: no clock, no real-time set-up, callgrind collection toggled around each cycle()");
  cmd->add_flag("--no-clock", opts->no_clock,
                "no per-part clock (figures are zero; for callgrind --toggle-collect runs without the client requests)");
  cmd->callback([&run, opts] { run = [opts] { return runBench(*opts); }; });
}

const CommandRegistrar kRegisterBench(addBenchCommand);

}  // namespace
}  // namespace ramo::cli
