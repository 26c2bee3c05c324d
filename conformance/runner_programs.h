// conformance/runner_programs.h — the conf_runner's program mode (runner_programs.cpp): GLUT
// programs from a manifest, rendered headless by both sides, each frame a case.
#pragma once
#include <set>
#include <string>
#include <vector>

#include "runner_common.h"

namespace confrun {

// One line of conformance/programs/programs.txt.
struct ProgramSpec {
  std::string name, exe;  // cases program_NAME_fF; executables EXE (ours) and EXE_ref
  int frames = 0, clockMs = 16;
  std::string tags;   // space-separated
  std::string input;  // GL_COMPAT_INPUT, may be empty
};

struct ProgramConfig {
  std::string outDir;
  std::vector<std::string> dirs;  // where EXE, EXE_ref and conf_glinfo_{ours,ref} are looked up
  Env oursEnv, refEnv;
  std::set<std::string> only;     // case names; empty: all
  int timeoutSeconds = 120;       // per program run
};

// Parses the manifest strictly; false with a message in *err.
bool loadPrograms(const std::string& path, std::vector<ProgramSpec>* out, std::string* err);
std::string programCaseName(const ProgramSpec& p, int frame);
// Renders the selected programs into ours/ref (dirs OUT/programs/{ours,ref}, one NAME.rgba per
// frame, listed/done/crashed filled as runSide does); notes get lines for the run's output.
void runPrograms(const ProgramConfig& cfg, const std::vector<ProgramSpec>& programs, SideRun& ours, SideRun& ref,
                 std::vector<std::string>& notes);

}  // namespace confrun
