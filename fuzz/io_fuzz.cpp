// fuzz/io_fuzz.cpp — libFuzzer harness for every reader in wolfpack/io/: the first byte picks the
// reader, the rest is the file it reads (written to a temporary file: the readers' API is a path).
// A reader may refuse its input only with io::ReadError; anything else — another exception, a
// crash, a sanitizer report, a hang (-timeout) — is a finding.
#include <wolfpack/io/euroc.hpp>
#include <wolfpack/io/g2o.hpp>
#include <wolfpack/io/mrclam.hpp>
#include <wolfpack/io/position_fixes.hpp>
#include <wolfpack/io/tum.hpp>
#include <wolfpack/io/victoria_park.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

// Selector bytes 0–4 keep the readers they had before g2o, MRCLAM and Victoria Park were added, so
// the saved findings and seeds still reach the reader they were found with.
constexpr std::uint8_t kReaders = 10;

// One file per process (libFuzzer's workers are processes), named like the reader expects.
std::string pathFor(std::uint8_t reader) {
  static const std::string dir = [] {
    const std::string d = std::filesystem::temp_directory_path().string() + "/wolfpack_io_fuzz_" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  static const char* const names[kReaders] = {"data.csv",       "groundtruth.csv",     "sensor.yaml",
                                              "fixes.csv",      "trajectory.tum",      "graph.g2o",
                                              "Odometry.dat",   "Measurement.dat",     "Landmark_Groundtruth.dat",
                                              "victoria_park.txt"};
  return dir + "/" + names[reader % kReaders];
}

template <class Read>
void readOrRefuse(Read&& read) {
  try {
    const auto rows = read();
    static_cast<void>(rows);
  } catch (const wolfpack::io::ReadError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t reader = data[0] % kReaders;
  const std::string path = pathFor(reader);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  using namespace wolfpack::io;
  switch (reader) {
    case 0: readOrRefuse([&] { return readEurocImu(path); }); break;
    case 1: readOrRefuse([&] { return readEurocGroundTruth(path); }); break;
    case 2: readOrRefuse([&] { return readEurocImuSensor(path); }); break;
    case 3: readOrRefuse([&] { return readPositionFixes(path); }); break;
    case 4: readOrRefuse([&] { return readTum(path); }); break;
    case 5: {  // the selector's tens digit picks the option: refuse or repair a bad information
      G2oReadOptions o;
      o.repair_information = (data[0] / kReaders) % 2 == 1;
      readOrRefuse([&] { return readG2o(path, o); });
      break;
    }
    case 6: readOrRefuse([&] { return readMrclamOdometry(path); }); break;
    case 7: readOrRefuse([&] { return readMrclamMeasurements(path); }); break;
    case 8:
      readOrRefuse([&] { return readMrclamLandmarks(path); });
      readOrRefuse([&] { return readMrclamBarcodes(path); });
      break;
    default: readOrRefuse([&] { return readVictoriaPark(path).odometry; }); break;
  }
  return 0;
}
