// Without libFuzzer (GCC builds): run the target on every file given (or every file of a
// directory given) and on a fixed set of seeded random inputs, so the fuzz targets still
// run as ordinary tests.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {
void runFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}
}  // namespace

int main(int argc, char** argv) {
  std::size_t files = 0;
  // -random=N: how many seeded random inputs (default 20000); the file-based loader targets
  // write each input to a file and ask for fewer, to keep `make test` short.
  long random_inputs = 20000;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("-random=", 0) == 0) {
      random_inputs = std::stol(arg.substr(8));
      continue;
    }
    const std::filesystem::path p(arg);
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        if (e.is_regular_file()) {
          runFile(e.path());
          ++files;
        }
      }
    } else {
      runFile(p);
      ++files;
    }
  }
  std::mt19937_64 rng(20261213);
  std::vector<std::uint8_t> buf;
  for (long k = 0; k < random_inputs; ++k) {
    buf.resize(rng() % 512);
    for (auto& b : buf) b = static_cast<std::uint8_t>(rng());
    LLVMFuzzerTestOneInput(buf.data(), buf.size());
  }
  std::printf("%zu corpus files and %ld seeded random inputs ran\n", files, random_inputs);
  return 0;
}
