// The property programs' main: NATGRAD_SEED, the one variable that changes every seed of the
// suite at once (docs/verification.md), replaces the seed in RapidCheck's RC_PARAMS.
#include <cstdlib>
#include <regex>
#include <string>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  if (const char* seed = std::getenv("NATGRAD_SEED")) {
    const char* params = std::getenv("RC_PARAMS");
    std::string updated = std::regex_replace(params ? params : "", std::regex("seed=\\S*"), "");
    updated = "seed=" + std::string(seed) + " " + updated;
    setenv("RC_PARAMS", updated.c_str(), 1);
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
