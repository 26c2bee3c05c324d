// conformance/Runner.cpp — conf_runner: renders every case with conf_ours and conf_ref (each its
// own process), compares them case by case against the bar (runner_compare.cpp), applies the
// tolerance manifest and the expected-failure list, and writes DIR/report.html, DIR/summary.json
// and DIR/png/*. Second opinions (other reference configurations) join the report, never the gate.
//
//   conf_runner --ours EXE --ref EXE --out DIR --tolerances FILE --xfail FILE
//               [--ours-env K=V]... [--ref-env K=V]... [--opinion NAME:K=V[,K=V]]...
//               [--only NAME[,NAME]]... [--timeout SECONDS_PER_CASE]
//               [--programs MANIFEST --program-dir DIR [--program-dir DIR]...]
//
// With --programs, the GLUT programs of MANIFEST (conformance/programs/programs.txt) are rendered
// headless too, by ours (EXE) and the reference (EXE_ref, found in a --program-dir), and each frame
// joins the results as case program_NAME_fFRAME (runner_programs.cpp).
//
// Writes DIR/ours, DIR/ref, DIR/<opinion>/ (each program's raw output, cases.tsv, info.txt and
// log.txt), DIR/png/NAME_{ours,ref,diff}.png and NAME_<opinion>{,_diff}.png (top-down),
// DIR/report.html and DIR/summary.json. Statuses: pass, fail, xfail (listed and missing the bar),
// xpass (listed and meeting it: counted as passed, reported so the list can be pruned), crash
// (either program died or hung in the case), missing (a side lacks it). "failed" counts fail,
// crash and missing, listed or not. The --timeout bounds each case, not the run.
//
// Exit status: 0 when every case not expected to fail meets the bar; 1 when one misses it, when
// either program crashes, or when a case is missing on one side; 2 for bad usage or manifests.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "runner_common.h"
#include "runner_programs.h"

namespace fs = std::filesystem;
using namespace confrun;

namespace {

int usage(const char* why) {
  if (why) std::fprintf(stderr, "conf_runner: %s\n", why);
  std::fprintf(stderr,
               "usage: conf_runner --ours EXE --ref EXE --out DIR --tolerances FILE --xfail FILE\n"
               "                   [--ours-env K=V]... [--ref-env K=V]... [--opinion NAME:K=V[,K=V]]...\n"
               "                   [--only NAME[,NAME]]... [--timeout SECONDS_PER_CASE (120)]\n"
               "                   [--programs MANIFEST --program-dir DIR [--program-dir DIR]...]\n");
  return 2;
}

bool parseKv(const std::string& s, Env& env) {
  const size_t eq = s.find('=');
  if (eq == 0 || eq == std::string::npos) return false;
  env.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  return true;
}

std::vector<std::string> splitCommas(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t c = s.find(',', start);
    std::string part = s.substr(start, c == std::string::npos ? std::string::npos : c - start);
    if (!part.empty()) out.push_back(part);
    if (c == std::string::npos) return out;
    start = c + 1;
  }
}

bool validLabel(const std::string& s) {
  if (s.empty() || s == "ours" || s == "ref" || s == "png") return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

const CaseInfo* findListed(const SideRun& s, const std::string& name) {
  for (const auto& c : s.listed)
    if (c.name == name) return &c;
  return nullptr;
}

// Why a side has no usable output for a case, or empty when it has.
std::string absence(const SideRun& s, const std::string& name) {
  if (!findListed(s, name)) return s.problems.empty() ? s.label + " does not register it" : s.label + " did not run";
  if (auto it = s.crashed.find(name); it != s.crashed.end())
    return s.label + (it->second.rfind("timeout", 0) == 0 ? " hung in it: " : " crashed in it: ") + it->second;
  if (!s.done.count(name)) return s.label + " did not render it";
  return "";
}

struct Options {
  std::string oursExe, refExe, out, tolPath, xfailPath;
  Env oursEnv, refEnv;
  std::vector<std::pair<std::string, Env>> opinions;
  std::vector<std::string> only;
  int timeout = 120;  // seconds per case
  std::string programs;                  // program-mode manifest, empty: none
  std::vector<std::string> programDirs;  // where its executables are
};

// The texturing bar of issue 3, for every case carrying a texturing tag: max channel difference
// <= 2/255 on >= 99.5 % of the compared pixels, mean <= 0.5/255, no pixel over 8/255.
bool hasTextureTag(const std::string& tags) {
  static const char* const kTags[] = {"tex-filter", "tex-wrap", "tex-format", "tex-env", "combine",
                                      "multitexture", "lod", "mipmap", "projective", "texture-matrix",
                                      "teximage-update", "pixel-store", "border", "npot",
                                      "reduced-precision", "depth-texture", "texgen-object",
                                      "texgen-eye", "texgen-sphere", "texgen-reflection",
                                      "texgen-normal", "normals", "cube-map",
                                      // issue 6: "same tolerance bar as the texturing issue"
                                      "lighting", "spot", "two-side", "color-material"};
  std::istringstream in(tags);
  for (std::string t; in >> t;)
    for (const char* k : kTags)
      if (t == k) return true;
  return false;
}
const Tolerance& textureBar() {
  static const Tolerance t = [] {
    Tolerance b;
    b.maxDiff = 2;
    b.maxOverFraction = 0.005;
    b.maxMean = 0.5;
    b.hardMax = 8;
    b.line = "(texturing bar: max_diff 2 on 99.5 %, mean <= 0.5, none over 8)";
    return b;
  }();
  return t;
}

void evaluateCase(CaseResult& r, const Options& opt, const SideRun& ours, const SideRun& ref,
                  const std::vector<SideRun>& opinions, const Manifests& man) {
  static const Tolerance kDefault;
  auto tolIt = man.tolerances.find(r.name);
  r.tolerance = tolIt == man.tolerances.end() ? nullptr : &tolIt->second;
  if (!r.tolerance && hasTextureTag(r.tags)) r.tolerance = &textureBar();
  const Tolerance& tol = r.tolerance ? *r.tolerance : kDefault;
  auto xIt = man.xfail.find(r.name);
  r.xfail = xIt == man.xfail.end() ? nullptr : &xIt->second;

  const std::string absOurs = absence(ours, r.name), absRef = absence(ref, r.name);
  const bool crashed = ours.crashed.count(r.name) || ref.crashed.count(r.name);
  const std::string pngBase = opt.out + "/png/" + r.name;
  // The near-edge mask comes from our side (the triangles our rasterizer received); none without it.
  const std::vector<unsigned char> mask =
      absOurs.empty() ? loadMask(ours.dir + "/" + r.name + ".edge", r.width, r.height)
                      : std::vector<unsigned char>(size_t(r.width) * r.height, 0);
  // A PNG that cannot be written is worth a line, not a failure: the metrics stand without it.
  auto report = [](bool ok, const std::string& path, const std::string& err) {
    if (!ok) std::fprintf(stderr, "conf_runner: cannot write %s: %s\n", path.c_str(), err.c_str());
  };
  auto png = [&](const Image& im, const std::string& path) {
    std::string err;
    report(writePng(im, path, &err), path, err);
  };
  auto diffPng = [&](const Image& a, const Image& b, const std::string& path) {
    std::string err;
    report(writeDiffPng(a, b, mask, tol, path, &err), path, err);
  };

  Image imOurs, imRef;
  if (absOurs.empty()) {
    imOurs = loadImage(ours.dir + "/" + r.name + ".rgba", r.width, r.height);
    if (imOurs.ok()) png(imOurs, pngBase + "_ours.png");
  }
  if (absRef.empty()) {
    imRef = loadImage(ref.dir + "/" + r.name + ".rgba", r.width, r.height);
    if (imRef.ok()) png(imRef, pngBase + "_ref.png");
  }

  if (!absOurs.empty() || !absRef.empty()) {
    r.status = crashed ? "crash" : "missing";
    if (!absOurs.empty()) r.reasons.push_back(absOurs);
    if (!absRef.empty()) r.reasons.push_back(absRef);
  } else {
    const CaseInfo& co = ours.done.at(r.name);
    const CaseInfo& cr = ref.done.at(r.name);
    r.metrics = compareImages(imOurs, imRef, mask, tol);
    compareValues(co, cr, "ref", r.metrics);
    const bool ok = meetsBar(r.metrics, tol, &r.reasons);
    if (co.width != cr.width || co.height != cr.height) {
      r.reasons.insert(r.reasons.begin(), "sizes differ: a stale build?");
      r.status = "fail";
    } else if (r.xfail) {
      r.status = ok ? "xpass" : "xfail";
    } else {
      r.status = ok ? "pass" : "fail";
    }
    if (r.metrics.valid) diffPng(imOurs, imRef, pngBase + "_diff.png");
  }

  for (const SideRun& op : opinions) {
    OpinionResult res;
    const std::string abs = absence(op, r.name);
    if (!abs.empty()) {
      res.status = op.crashed.count(r.name) ? "crash" : "missing";
      res.note = abs;
    } else if (!imOurs.ok()) {
      res.status = "missing";
      res.note = "no image of ours to compare with";
    } else {
      const Image im = loadImage(op.dir + "/" + r.name + ".rgba", r.width, r.height);
      res.vsOurs = compareImages(imOurs, im, mask, tol);
      compareValues(ours.done.at(r.name), op.done.at(r.name), op.label, res.vsOurs);
      res.status = meetsBar(res.vsOurs, tol, nullptr) ? "pass" : "fail";
      res.refMaxDiff = maxDiffBothDrawn(im, imRef);
      if (im.ok()) {
        png(im, pngBase + "_" + op.label + ".png");
        diffPng(imOurs, im, pngBase + "_" + op.label + "_diff.png");
      }
    }
    r.opinions[op.label] = res;
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const char* v = nullptr;
    if (a == "--ours" && (v = value())) opt.oursExe = v;
    else if (a == "--ref" && (v = value())) opt.refExe = v;
    else if (a == "--out" && (v = value())) opt.out = v;
    else if (a == "--tolerances" && (v = value())) opt.tolPath = v;
    else if (a == "--xfail" && (v = value())) opt.xfailPath = v;
    else if (a == "--ours-env" && (v = value())) {
      if (!parseKv(v, opt.oursEnv)) return usage("--ours-env wants K=V");
    } else if (a == "--ref-env" && (v = value())) {
      if (!parseKv(v, opt.refEnv)) return usage("--ref-env wants K=V");
    } else if (a == "--opinion" && (v = value())) {
      const std::string s = v;
      const size_t colon = s.find(':');
      if (colon == std::string::npos || !validLabel(s.substr(0, colon)))
        return usage("--opinion wants NAME:K=V[,K=V] with NAME in [a-z0-9_-], not ours/ref/png");
      Env env;
      for (const auto& kv : splitCommas(s.substr(colon + 1)))
        if (!parseKv(kv, env)) return usage("--opinion wants NAME:K=V[,K=V]");
      for (const auto& [n, e] : opt.opinions)
        if (n == s.substr(0, colon)) return usage("--opinion names repeat");
      opt.opinions.emplace_back(s.substr(0, colon), env);
    } else if (a == "--only" && (v = value())) {
      for (auto& n : splitCommas(v)) opt.only.push_back(n);
    } else if (a == "--programs" && (v = value())) {
      opt.programs = v;
    } else if (a == "--program-dir" && (v = value())) {
      opt.programDirs.push_back(v);
    } else if (a == "--timeout" && (v = value())) {
      opt.timeout = std::max(1, std::atoi(v));
    } else {
      return usage(("unexpected argument " + a).c_str());
    }
  }
  if (opt.oursExe.empty() || opt.refExe.empty() || opt.out.empty() || opt.tolPath.empty() || opt.xfailPath.empty())
    return usage("--ours, --ref, --out, --tolerances and --xfail are required");

  std::string manErr;
  const Manifests man = loadManifests(opt.tolPath, opt.xfailPath, &manErr);
  if (!manErr.empty()) {
    std::fprintf(stderr, "%s", manErr.c_str());
    return 2;
  }
  std::vector<ProgramSpec> programs;
  if (!opt.programs.empty()) {
    if (opt.programDirs.empty()) return usage("--programs needs at least one --program-dir");
    if (!loadPrograms(opt.programs, &programs, &manErr)) {
      std::fprintf(stderr, "%s", manErr.c_str());
      return 2;
    }
  }

  const auto t0 = std::chrono::steady_clock::now();
  RunInfo run;
  {
    char buf[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    run.started = buf;
  }
  std::error_code ec;
  fs::create_directories(opt.out, ec);
  fs::remove_all(opt.out + "/png", ec);
  fs::create_directories(opt.out + "/png", ec);
  if (ec) {
    std::fprintf(stderr, "conf_runner: cannot create %s/png: %s\n", opt.out.c_str(), ec.message().c_str());
    return 2;
  }
  run.outDir = fs::absolute(opt.out).string();

  SideRun ours, ref;
  ours.label = "ours", ours.exe = opt.oursExe, ours.dir = opt.out + "/ours", ours.env = opt.oursEnv;
  ref.label = "ref", ref.exe = opt.refExe, ref.dir = opt.out + "/ref", ref.env = opt.refEnv;
  std::vector<SideRun> opinions(opt.opinions.size());
  for (size_t i = 0; i < opinions.size(); ++i) {
    SideRun& s = opinions[i];
    // An opinion named ours-* runs our program (e.g. ours-exact: the exact profile, reported
    // beside the gating llvmpipe profile, never gated); any other runs the reference's.
    s.label = opt.opinions[i].first, s.dir = opt.out + "/" + s.label;
    const bool oursSide = s.label.rfind("ours-", 0) == 0;
    s.exe = oursSide ? opt.oursExe : opt.refExe;
    s.env = oursSide ? Env{} : opt.refEnv;
    for (const auto& kv : opt.opinions[i].second) {
      auto it = std::find_if(s.env.begin(), s.env.end(), [&](const auto& e) { return e.first == kv.first; });
      if (it != s.env.end()) it->second = kv.second;
      else s.env.push_back(kv);
    }
  }

  // All sides at once: they are separate processes writing separate directories.
  {
    std::vector<SideRun*> sides{&ours, &ref};
    for (auto& s : opinions) sides.push_back(&s);
    std::vector<std::thread> threads(sides.size());
    for (size_t i = 0; i < sides.size(); ++i)
      threads[i] = std::thread([s = sides[i], &opt] { runSide(*s, opt.only, opt.timeout); });
    for (auto& t : threads) t.join();
  }
  // Then the programs (after the cases: both compete for the same two cores).
  SideRun progOurs, progRef;
  std::vector<std::string> programNotes;
  if (!programs.empty()) {
    ProgramConfig pc;
    pc.outDir = opt.out, pc.dirs = opt.programDirs, pc.oursEnv = opt.oursEnv, pc.refEnv = opt.refEnv;
    pc.only.insert(opt.only.begin(), opt.only.end());
    pc.timeoutSeconds = opt.timeout;
    runPrograms(pc, programs, progOurs, progRef, programNotes);
    for (const auto& n : programNotes) std::printf("note: %s\n", n.c_str());
  }
  run.ours = &ours;
  run.ref = &ref;
  for (const auto& s : opinions) run.opinions.push_back(&s);

  bool programProblem = false;
  for (const SideRun* s : {&ours, &ref, &progOurs, &progRef}) {
    for (const auto& p : s->problems) std::printf("PROBLEM %s: %s\n", s->label.c_str(), p.c_str());
    programProblem |= !s->problems.empty() || !s->crashed.empty();
  }
  for (const auto& s : opinions)
    for (const auto& p : s.problems) std::printf("note: second opinion %s: %s\n", s.label.c_str(), p.c_str());

  // Every case either side registers, in our registration order, then the reference's extras.
  std::vector<CaseResult> results;
  std::set<std::string> seen;
  for (const SideRun* s : {&ours, &ref})
    for (const CaseInfo& c : s->listed)
      if (seen.insert(c.name).second) {
        CaseResult r;
        r.name = c.name, r.tags = c.tags, r.width = c.width, r.height = c.height;
        r.order = int(results.size());
        results.push_back(r);
      }
  // The program frames, after every case, evaluated against the program sides (no opinions).
  const size_t caseCount = results.size();
  for (const CaseInfo& c : progOurs.listed)
    if (seen.insert(c.name).second) {
      CaseResult r;
      r.name = c.name, r.tags = c.tags, r.width = c.width, r.height = c.height;
      r.order = int(results.size());
      results.push_back(r);
    }
  for (const ProgramSpec& p : programs)
    for (int f = 0; f < p.frames; ++f) seen.insert(programCaseName(p, f));
  for (const auto& n : opt.only)
    if (!seen.count(n) && ours.problems.empty() && ref.problems.empty()) {
      std::fprintf(stderr, "conf_runner: --only names %s, which neither program registers\n", n.c_str());
      return 2;
    }

  {
    std::atomic<size_t> next{0};
    const unsigned nThreads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    std::vector<std::thread> workers(nThreads);
    for (auto& w : workers)
      w = std::thread([&] {
        for (size_t i; (i = next++) < results.size();) {
          if (i < caseCount) evaluateCase(results[i], opt, ours, ref, opinions, man);
          else evaluateCase(results[i], opt, progOurs, progRef, {}, man);
        }
      });
    for (auto& w : workers) w.join();
  }

  long passed = 0, failed = 0, xfailed = 0;
  std::vector<std::string> xpassNames;
  for (const CaseResult& r : results) {
    if (r.status == "pass") {
      ++passed;
    } else if (r.status == "xpass") {
      ++passed;
      xpassNames.push_back(r.name);
      std::printf("XPASS %s: meets the bar but is listed in %s; remove it so the list stays true\n",
                  r.name.c_str(), opt.xfailPath.c_str());
    } else if (r.status == "xfail") {
      ++xfailed;
    } else {
      ++failed;
      std::string why;
      for (const auto& s : r.reasons) why += (why.empty() ? "" : "; ") + s;
      std::string upper = r.status;
      for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
      std::printf("%s %s [%s]: %s\n", upper.c_str(), r.name.c_str(), r.tags.c_str(), why.c_str());
    }
  }
  if (opt.only.empty()) {
    for (const auto& [n, t] : man.tolerances)
      if (!seen.count(n)) std::printf("note: %s names %s, which no program registers\n", opt.tolPath.c_str(), n.c_str());
    for (const auto& [n, x] : man.xfail)
      if (!seen.count(n)) std::printf("note: %s names %s, which no program registers\n", opt.xfailPath.c_str(), n.c_str());
  }

  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeSummaryJson(opt.out + "/summary.json", results, run, opt.refEnv);
  writeHtml(opt.out + "/report.html", results, run);

  std::printf("report: %s/report.html\n", run.outDir.c_str());
  std::printf("conformance: %ld expected failures, %zu xpass%s\n", xfailed, xpassNames.size(),
              xpassNames.empty() ? "" : " (update the expected-failure list)");
  std::printf("conformance: %ld passed, %ld failed\n", passed, failed);
  if (results.empty()) std::printf("conformance: no cases ran\n");
  return failed > 0 || programProblem || results.empty() ? 1 : 0;
}
