// The fuzzing harness's one step, shared by the libFuzzer target (fuzz_target.cpp, built by
// scripts/fuzz) and the deterministic slice in the test suite (test_fuzz_slice.cpp): one
// input runs as a script in a fresh session with small limits, files confined to the working
// folder and the shell refused. An input may fail with an ERROR (that is what most do); a
// crash, a sanitizer report or an exception other than the interpreter's is a finding.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sph::fuzz {

// Limits that keep every input short: particles, steps per run, lines executed.
inline constexpr double kMaxParticles = 3000;
inline constexpr long kMaxRunSteps = 50;
inline constexpr long kMaxLines = 400;

// Sets up the process once: files confined (io/path_policy.h) to a fresh scratch folder that
// becomes the working folder, one OpenMP thread. Returns the folder.
std::string prepareProcess();

// Runs one input; returns the ERROR text the script ended with ("" when it ran to its end).
// Empties the scratch folder afterwards.
std::string runOneInput(std::string_view input);

// Every script in share/ (examples, benchmarks, validation cases) and tests/fuzz/seeds/.
std::vector<std::string> seedFiles(const std::string& sourceDir);
// The text of a seed as the corpus holds it: a script of share/ comes after
// tests/fuzz/share_preamble.sph, which shrinks its scene to the harness's limits.
std::string seedInput(const std::string& sourceDir, const std::string& file);

}  // namespace sph::fuzz
