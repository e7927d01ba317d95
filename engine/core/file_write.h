#pragma once
// Writing output files whole or not at all (README, "Errors"): the bytes go
// to "<file>.tmp" beside the file, which is renamed over `file` only once
// every byte is written and closed. A full disk, a missing permission or a
// folder in the way leaves no file that looks complete (the temporary is
// removed) and throws OutputError naming the file and the operating
// system's reason, e.g. "out/rgb/000003.png: cannot write: No space left on
// device". A process killed mid-write leaves at most a ".tmp" file.
// (No fsync: this guards against failed writes and killed processes, not a
// power cut.)

#include <filesystem>
#include <string_view>

namespace hallway {

// The temporary name a write goes through: "<file>.tmp".
std::filesystem::path TemporaryFileFor(const std::filesystem::path& file);

void WriteFileAtomically(const std::filesystem::path& file, std::string_view bytes);

}  // namespace hallway
