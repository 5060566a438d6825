// Atomic file writes: the content goes to "PATH.tmp" in the same folder, is flushed,
// then renamed over PATH, so a reader (or a run killed mid-write) sees the old file
// or the new one, never half of one. Throws std::runtime_error naming the file.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace rw::output {

void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// For writers that take a path: write(temp path), then the rename.
void write_atomic_with(const std::filesystem::path& path, const std::function<void(const std::filesystem::path&)>& write);

}  // namespace rw::output
