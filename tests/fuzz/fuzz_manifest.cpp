// Fuzz target: a sequence folder's manifest.json, read by
// SequenceReader::Open beside the real files of a small sequence (written
// once, at start-up, by the sequence writer with a fake renderer).
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "sim/sequence_reader.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/fuzz_sequence.h"

namespace {

// The sequence's folder, written once and removed at exit (the path is
// never destroyed: the exit handler runs after static destructors).
const std::filesystem::path& SequenceDir() {
  static const std::filesystem::path* dir = [] {
    const auto* d = new std::filesystem::path(std::filesystem::temp_directory_path() / ("hallway_fuzz_manifest_" + std::to_string(::getpid())));
    hallway::fuzz::WriteSmallSequence(*d);
    std::atexit([] { std::filesystem::remove_all(SequenceDir()); });
    return d;
  }();
  return *dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hallway;
  const std::filesystem::path dir = SequenceDir();
  {
    std::ofstream out(dir / "manifest.json", std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  fuzz::ExpectReadOrOneLineError([&] {
    const SequenceReader reader = SequenceReader::Open(dir);
    for (int i = 0; i < reader.size() && i < 4; ++i) reader.ReadFrame(i, /*images=*/false);
  });
  return 0;
}
