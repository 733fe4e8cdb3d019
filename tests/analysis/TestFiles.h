#pragma once
// Test inputs written to a per-process temporary directory.
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace denseBed::analysis::test {

inline std::string tempDir() {
    static const std::string dir = [] {
        auto d = std::filesystem::temp_directory_path() / ("denseBed-analysisTests-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d.string();
    }();
    return dir;
}

// Writes `text` to <tempDir>/<name> (sub-directories created) and returns the path.
inline std::string writeFile(const std::string& name, const std::string& text) {
    const std::filesystem::path p = std::filesystem::path(tempDir()) / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

inline std::string tempPath(const std::string& name) {
    const std::filesystem::path p = std::filesystem::path(tempDir()) / name;
    std::filesystem::create_directories(p.parent_path());
    return p.string();
}

}  // namespace denseBed::analysis::test
