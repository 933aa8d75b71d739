#pragma once
// Helpers of the example programs' end-to-end tests: run one, read its files, start from an empty directory.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace demps::test {

/// Runs build/examples/<example> --quiet <args>, output to log; the exit status.
inline int run_example(const std::string& example, const std::string& args, const std::filesystem::path& log) {
  const std::string cmd =
      std::string(DEMPS_EXAMPLES_DIR) + "/" + example + " --quiet " + args + " > " + log.string() + " 2>&1";
  return std::system(cmd.c_str());
}

/// A file's bytes as a string.
inline std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// The number after "name": in a summary.json (the test fails if the key is missing).
inline double summary_metric(const std::string& json, const std::string& name) {
  const auto at = json.find("\"" + name + "\":");
  REQUIRE(at != std::string::npos);
  return std::stod(json.substr(at + name.size() + 3));
}

/// An empty directory <tmp>/name.
inline std::filesystem::path fresh_dir(const char* name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace demps::test
