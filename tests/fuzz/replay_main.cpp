// Runs a libFuzzer target's LLVMFuzzerTestOneInput on every file of the given files or folders
// (sorted), without libFuzzer: the GCC + ASan/UBSan test build replays the checked-in corpora
// (seeds and every input that once crashed) as a regression test. Exit 0 when all ran; a
// crash, a sanitizer report or a violated invariant aborts (non-zero exit).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path p(argv[i]);
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else if (std::filesystem::is_regular_file(p)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "replay: no such file or folder: %s\n", argv[i]);
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "replay: no input files\n");
    return 2;
  }
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // libFuzzer's contract: a target returns 0 (or -1 to reject an input from the corpus).
    const int rc =
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    if (rc != 0 && rc != -1) {
      std::fprintf(stderr, "replay: %s: target returned %d\n", f.string().c_str(), rc);
      return 1;
    }
  }
  std::printf("replay: %zu inputs ran\n", files.size());
  return 0;
}
