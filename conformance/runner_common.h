// conformance/runner_common.h — the conf_runner's shared types: one side's run of a case program,
// the manifests, the per-case comparison and its outcome. Runner.cpp drives; runner_proc.cpp runs
// the programs; runner_compare.cpp measures and draws; runner_report.cpp writes HTML and JSON.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace confrun {

using Env = std::vector<std::pair<std::string, std::string>>;

// One case as a program listed or rendered it (a line of `--list` or of cases.tsv).
struct CaseInfo {
  std::string name, tags;
  int width = 0, height = 0;
  std::vector<std::pair<std::string, std::string>> values;  // recorded values, in order
};

// One program (ours, the reference, or a second opinion) rendering the selected cases into dir.
struct SideRun {
  std::string label;  // "ours", "ref", or the opinion's name
  std::string exe, dir;
  Env env;                                       // set on top of the runner's environment
  std::vector<CaseInfo> listed;                  // from --list, registration order
  std::map<std::string, CaseInfo> done;          // rendered and recorded in cases.tsv
  std::map<std::string, std::string> crashed;    // case -> how the program died in it
  std::vector<std::string> problems;             // whole-program failures, for the report
  std::map<std::string, std::optional<std::string>> info;  // info.txt; env.X unset -> nullopt
  int restarts = 0;
};

struct Tolerance {
  int maxDiff = 1;       // per-channel bar outside the near-edge mask, in unorm8 steps
  long maxOver = 0;      // pixels drawn on both sides allowed beyond maxDiff
  long maxCoverage = 0;  // drawn/not-drawn disagreements allowed outside the mask
  std::optional<double> minPsnr;
  // The texturing bar (issue 3): at most this fraction of `compared` pixels beyond maxDiff, a mean
  // per-pixel max-channel difference at most maxMean steps, and no pixel beyond hardMax steps.
  std::optional<double> maxOverFraction, maxMean;
  std::optional<int> hardMax;
  std::string line;      // the manifest line (with its reason), empty if defaults
};

struct XFail {
  std::string measured, reason, line;
};

struct Manifests {
  std::map<std::string, Tolerance> tolerances;
  std::map<std::string, XFail> xfail;
};

// What comparing one side against ours measured. Pixel counts are over the case's viewport.
struct Metrics {
  bool valid = false;  // both images present and of the right size
  long drawnOurs = 0, drawnOther = 0, drawn = 0;  // drawn = differs from the sentinel on either side
  long edgePixels = 0;          // drawn pixels under the near-edge mask
  long compared = 0;            // drawn on both sides and outside the mask: the channel bar's domain
  long coverageMismatch = 0;    // outside the mask, drawn on exactly one side (gating)
  long coverageMismatchEdge = 0;// under the mask, drawn on exactly one side
  long edgeMismatches = 0;      // under the mask and differing (coverage, or a channel beyond 1)
  int maxDiff = 0;              // max |a-b| over `compared`, unorm8 steps (gating, with tolerance)
  int maxX = -1, maxY = -1;     // where, in GL window coordinates (y up)
  long over1 = 0;               // `compared` pixels with a channel beyond 1/255
  long overTolerance = 0;       // `compared` pixels with a channel beyond the case's max_diff
  long differing = 0;           // `compared` pixels with any difference at all
  double meanDiff = 0;          // mean over `compared` of each pixel's max channel difference
  std::optional<double> psnr;   // over `compared`, RGBA; empty when identical (infinite)
  int maxDiffAll = 0;           // max |a-b| over every pixel drawn on both sides, mask included
  std::vector<std::string> valueMismatches;  // "key: ours=... ref=..."
};

struct OpinionResult {
  std::string status;  // "pass", "fail", "crash", "missing"
  Metrics vsOurs;
  int refMaxDiff = -1;  // opinion vs gating reference, over pixels both drew (-1: unknown)
  std::string note;
};

struct CaseResult {
  std::string name, tags;
  int width = 0, height = 0;
  int order = 0;  // registration order
  std::string status;  // pass, fail, xfail, xpass, crash, missing
  std::vector<std::string> reasons;  // why it misses the bar (empty on pass)
  Metrics metrics;
  const Tolerance* tolerance = nullptr;  // null: defaults
  const XFail* xfail = nullptr;
  std::map<std::string, OpinionResult> opinions;
};

struct RunInfo {
  const SideRun* ours = nullptr;
  const SideRun* ref = nullptr;
  std::vector<const SideRun*> opinions;
  std::string outDir;
  std::string started;  // local time
  double seconds = 0;
};

// runner_proc.cpp
struct ProcStatus {
  bool ok = false;
  bool started = false;
  std::string how;  // "exit 0", "exit 3", "signal 11 (Segmentation fault)", "timeout after 600 s"
};
ProcStatus runProcess(const std::string& exe, const std::vector<std::string>& args, const Env& env,
                      const std::string& stdoutPath, const std::string& stderrPath, int timeoutSeconds,
                      const std::string& progressPath = "");
// Lists the selected cases, then renders them, restarting after a crash with the cases not yet
// rendered (the crashed one left out), so that one crashing case hides no others.
// timeoutSeconds bounds each case (and the --list run), not the whole run.
void runSide(SideRun& side, const std::vector<std::string>& only, int timeoutSeconds);

// runner_compare.cpp
struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> rgba;  // bottom-up rows, as the harness wrote them
  bool ok() const { return w > 0 && rgba.size() == size_t(w) * h * 4; }
};
Image loadImage(const std::string& path, int w, int h);
std::vector<unsigned char> loadMask(const std::string& path, int w, int h);  // zeros if absent
Metrics compareImages(const Image& ours, const Image& other, const std::vector<unsigned char>& mask,
                      const Tolerance& tol);
bool meetsBar(const Metrics& m, const Tolerance& tol, std::vector<std::string>* reasons);
void compareValues(const CaseInfo& ours, const CaseInfo& other, const std::string& otherLabel,
                   Metrics& m);
bool writePng(const Image& img, const std::string& path, std::string* err);
bool writeDiffPng(const Image& ours, const Image& other, const std::vector<unsigned char>& mask,
                  const Tolerance& tol, const std::string& path, std::string* err);
int maxDiffBothDrawn(const Image& a, const Image& b);

// runner_report.cpp
Manifests loadManifests(const std::string& tolPath, const std::string& xfailPath, std::string* err);
void writeSummaryJson(const std::string& path, const std::vector<CaseResult>& results, const RunInfo& run,
                      const Env& refEnv);
void writeHtml(const std::string& path, const std::vector<CaseResult>& results, const RunInfo& run);
int statusRank(const std::string& status);  // failures first

}  // namespace confrun
