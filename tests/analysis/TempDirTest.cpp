// Removes the per-process directory of test inputs (TestFiles.h) when the test program ends.
#include <gtest/gtest.h>

#include <filesystem>

#include "TestFiles.h"

namespace {

class RemoveTempDir : public ::testing::Environment {
public:
    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(denseBed::analysis::test::tempDir(), ec);
    }
};

const auto* registered = ::testing::AddGlobalTestEnvironment(new RemoveTempDir);

}  // namespace
