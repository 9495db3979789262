// Test helper: a fresh folder under the working directory for a test's run files, removed when the
// test program ends (the run-file, restart and output tests of io, bonds and the backends).
#pragma once

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace touchdown::io::test {

/// The folder NAME under the current directory, emptied now and removed at the program's exit.
inline std::filesystem::path fresh_test_folder(const std::string& name) {
  struct Cleanup {
    std::vector<std::filesystem::path> folders;
    ~Cleanup() {
      std::error_code ec;
      for (const std::filesystem::path& f : folders) std::filesystem::remove_all(f, ec);
    }
  };
  static Cleanup cleanup;
  const std::filesystem::path p = std::filesystem::current_path() / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  cleanup.folders.push_back(p);
  return p;
}

}  // namespace touchdown::io::test
