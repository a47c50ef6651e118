#pragma once
// Write a whole file so readers never see a partial one: write PATH.tmp, then rename.

#include <filesystem>
#include <string>

namespace valvefsi::io {

// Throws std::runtime_error naming the file if it cannot be written or renamed.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace valvefsi::io
