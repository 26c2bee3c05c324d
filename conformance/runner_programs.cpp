// conformance/runner_programs.cpp — the conf_runner's program mode (issue 8): GLUT programs listed
// in a manifest (conformance/programs/programs.txt) rendered headless by ours and by the same
// program built on the reference GLUT (OSMesa + libGLU), each frame laid out as one case of the
// harness's kind (program_NAME_fFRAME.rgba, rows bottom-up, in two SideRuns), so Runner.cpp
// compares, reports and applies the manifests to them exactly as to any case.
//
// The reference side runs with MESA_GL_VERSION_OVERRIDE set to our GL version and
// MESA_EXTENSION_OVERRIDE set to "-GL_foo" for every extension the reference lists and we do not,
// both computed at run time from conf_glinfo_ours / conf_glinfo_ref (programs/GlInfo.cpp); the
// probe is run again under the overrides to check that they took hold.
//
// Our side runs with libconf_program_edges.so preloaded (programs/EdgeShim.cpp), which writes the
// near-edge mask of every swapped frame, so program frames are forgiven exactly where cases are;
// without the shim (not found in a --program-dir) every pixel is compared, and a note says so.
// The programs clear their whole window, so every pixel counts as drawn on both sides.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "runner_programs.h"

namespace confrun {
namespace fs = std::filesystem;

namespace {

bool nameOk(const std::string& s, bool exe) {
  if (s.empty() || s.size() > 64) return false;
  return std::all_of(s.begin(), s.end(), [exe](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           (exe && ((c >= 'A' && c <= 'Z') || c == '-' || c == '.'));
  });
}

bool toInt(const std::string& s, long lo, long hi, int* out) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end || v < lo || v > hi) return false;
  *out = int(v);
  return true;
}

struct GlInfo {
  std::string version, renderer;
  std::vector<std::string> extensions;  // in the order listed
  std::string how;                      // empty when the probe ran
};

GlInfo probe(const std::string& exe, const Env& env, const std::string& dir, const std::string& tag) {
  GlInfo g;
  const std::string out = dir + "/glinfo_" + tag + ".txt", err = dir + "/glinfo_" + tag + ".log";
  std::error_code ec;
  fs::remove(out, ec);
  const ProcStatus st = runProcess(exe, {}, env, out, err, 60);
  if (!st.ok) {
    g.how = "`" + exe + "` " + st.how + " (see " + err + ")";
    return g;
  }
  std::ifstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("version=", 0) == 0) g.version = line.substr(8);
    else if (line.rfind("renderer=", 0) == 0) g.renderer = line.substr(9);
    else if (line.rfind("extension=", 0) == 0) g.extensions.push_back(line.substr(10));
  }
  if (g.version.empty()) g.how = "`" + exe + "` printed no version (see " + out + ")";
  return g;
}

// "1.5 gl_compat 0.1.0" -> "1.5"; empty when the string does not start with MAJOR.MINOR.
std::string majorMinor(const std::string& v) {
  size_t i = 0;
  while (i < v.size() && std::isdigit(static_cast<unsigned char>(v[i]))) ++i;
  if (i == 0 || i >= v.size() || v[i] != '.') return "";
  size_t j = i + 1;
  while (j < v.size() && std::isdigit(static_cast<unsigned char>(v[j]))) ++j;
  return j == i + 1 ? "" : v.substr(0, j);
}

// A headless PNG (top-down, RGB or RGBA) as the harness's buffer: RGBA8, rows bottom-up.
bool pngToRgba(const std::string& png, const std::string& rgbaPath, int* w, int* h, std::string* err) {
  auto in = OIIO::ImageInput::open(png);
  if (!in) return *err = "cannot read " + png, false;
  const OIIO::ImageSpec spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.width > 8192 || spec.height > 8192 || spec.nchannels < 3)
    return *err = png + ": unexpected image shape", false;
  const int nc = std::min(spec.nchannels, 4);
  std::vector<unsigned char> px(size_t(spec.width) * spec.height * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::UINT8, px.data())) return *err = png + ": " + in->geterror(), false;
  std::vector<unsigned char> out(size_t(spec.width) * spec.height * 4);
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      const unsigned char* s = &px[(size_t(spec.height - 1 - y) * spec.width + x) * nc];
      unsigned char* d = &out[(size_t(y) * spec.width + x) * 4];
      d[0] = s[0], d[1] = s[1], d[2] = s[2], d[3] = nc == 4 ? s[3] : 255;
    }
  std::ofstream f(rgbaPath, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(out.data()), std::streamsize(out.size()));
  if (!f) return *err = "cannot write " + rgbaPath, false;
  *w = spec.width, *h = spec.height;
  return true;
}

std::string findExe(const std::vector<std::string>& dirs, const std::string& name) {
  for (const auto& d : dirs) {
    const fs::path p = fs::path(d) / name;
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

bool loadPrograms(const std::string& path, std::vector<ProgramSpec>* out, std::string* err) {
  std::ifstream in(path);
  if (!in) return *err = "conf_runner: cannot read " + path + "\n", false;
  std::set<std::string> names;
  int lineNo = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNo;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream f(line);
    std::vector<std::string> tok;
    for (std::string t; f >> t;) tok.push_back(t);
    if (tok.empty()) continue;
    const std::string where = path + ":" + std::to_string(lineNo) + ": ";
    ProgramSpec p;
    if (tok.size() != 6) return *err = where + "want NAME EXE FRAMES CLOCK_MS TAGS INPUT\n", false;
    p.name = tok[0], p.exe = tok[1];
    if (!nameOk(p.name, false)) return *err = where + "NAME must be [a-z0-9_]+\n", false;
    if (!nameOk(p.exe, true)) return *err = where + "EXE must be a file name, no directories\n", false;
    if (!toInt(tok[2], 1, 1000, &p.frames)) return *err = where + "FRAMES must be 1..1000\n", false;
    if (!toInt(tok[3], 1, 100000, &p.clockMs)) return *err = where + "CLOCK_MS must be 1..100000\n", false;
    p.tags = tok[4];
    std::replace(p.tags.begin(), p.tags.end(), ',', ' ');
    p.input = tok[5] == "-" ? "" : tok[5];
    if (!names.insert(p.name).second) return *err = where + "program " + p.name + " listed twice\n", false;
    out->push_back(std::move(p));
  }
  return true;
}

std::string programCaseName(const ProgramSpec& p, int frame) {
  return "program_" + p.name + "_f" + std::to_string(frame);
}

void runPrograms(const ProgramConfig& cfg, const std::vector<ProgramSpec>& programs, SideRun& ours, SideRun& ref,
                 std::vector<std::string>& notes) {
  ours.label = "ours", ref.label = "ref";
  ours.dir = cfg.outDir + "/programs/ours", ref.dir = cfg.outDir + "/programs/ref";
  std::error_code ec;
  for (SideRun* s : {&ours, &ref}) {
    fs::remove_all(s->dir, ec);
    fs::create_directories(s->dir, ec);
    if (ec) {
      s->problems.push_back("cannot create " + s->dir + ": " + ec.message());
      return;
    }
  }
  const std::string dir = cfg.outDir + "/programs";
  auto selected = [&](const ProgramSpec& p) {
    bool wanted = cfg.only.empty();
    for (int f = 0; f < p.frames && !wanted; ++f) wanted = cfg.only.count(programCaseName(p, f)) > 0;
    return wanted;
  };
  if (std::none_of(programs.begin(), programs.end(), selected)) return;  // --only names none of them

  // The overrides: our version, and "-GL_x" for each extension only the reference has.
  const std::string infoOurs = findExe(cfg.dirs, "conf_glinfo_ours"), infoRef = findExe(cfg.dirs, "conf_glinfo_ref");
  Env refEnv = cfg.refEnv;
  if (infoOurs.empty() || infoRef.empty()) {
    ref.problems.push_back("conf_glinfo_ours / conf_glinfo_ref not found in the --program-dir directories");
    return;
  }
  const GlInfo go = probe(infoOurs, cfg.oursEnv, dir, "ours"), gr = probe(infoRef, cfg.refEnv, dir, "ref");
  if (!go.how.empty()) return ours.problems.push_back(go.how);
  if (!gr.how.empty()) return ref.problems.push_back(gr.how);
  const std::string version = majorMinor(go.version);
  if (version.empty()) return ours.problems.push_back("our GL_VERSION \"" + go.version + "\" has no MAJOR.MINOR");
  const std::set<std::string> oursExt(go.extensions.begin(), go.extensions.end());
  std::string disable;
  int disabled = 0;
  for (const auto& e : gr.extensions)
    if (!oursExt.count(e)) disable += (disable.empty() ? "-" : " -") + e, ++disabled;
  refEnv.emplace_back("MESA_GL_VERSION_OVERRIDE", version);
  refEnv.emplace_back("MESA_EXTENSION_OVERRIDE", disable);
  ref.env = refEnv;
  ours.env = cfg.oursEnv;

  // Did they take hold? The version must now start with ours, and the reference may list only
  // extensions we list too (Mesa refuses to disable a few always-on ones: named in a note).
  const GlInfo gc = probe(infoRef, refEnv, dir, "ref_overridden");
  if (!gc.how.empty()) return ref.problems.push_back(gc.how);
  std::string stuck;
  for (const auto& e : gc.extensions)
    if (!oursExt.count(e)) stuck += " " + e;
  {
    std::ofstream o(dir + "/overrides.txt");
    o << "ours: " << go.version << " (" << go.extensions.size() << " extensions)\n"
      << "ref: " << gr.version << " (" << gr.extensions.size() << " extensions)\n"
      << "MESA_GL_VERSION_OVERRIDE=" << version << "\nMESA_EXTENSION_OVERRIDE=" << disable << "\n"
      << "ref overridden: " << gc.version << " (" << gc.extensions.size() << " extensions)\n"
      << "still listed by the reference, not by us:" << (stuck.empty() ? " none" : stuck) << "\n";
  }
  notes.push_back("programs: reference run with MESA_GL_VERSION_OVERRIDE=" + version + " and " +
                  std::to_string(disabled) + " extensions disabled; it now reports \"" + gc.version + "\" and " +
                  std::to_string(gc.extensions.size()) + " extensions (ours " + std::to_string(go.extensions.size()) +
                  ")" + (stuck.empty() ? "" : "; still listed though we lack them:" + stuck));
  if (majorMinor(gc.version) != version)
    ref.problems.push_back("MESA_GL_VERSION_OVERRIDE=" + version + " did not take: the reference reports " + gc.version);

  // Every selected program on both sides: jobs (program, side) on two workers (the CI machine
  // has two cores; the programs themselves may thread).
  struct Job {
    const ProgramSpec* p;
    SideRun* side;
    std::string exe;
  };
  std::vector<Job> jobs;
  for (const ProgramSpec& p : programs) {
    if (!selected(p)) continue;
    for (int f = 0; f < p.frames; ++f) {
      const std::string n = programCaseName(p, f);
      if (!cfg.only.empty() && !cfg.only.count(n)) continue;
      CaseInfo c;
      c.name = n, c.tags = p.tags;
      ours.listed.push_back(c);
      ref.listed.push_back(c);
    }
    jobs.push_back({&p, &ours, p.exe});
    jobs.push_back({&p, &ref, p.exe + "_ref"});
  }
  const std::string shim = findExe(cfg.dirs, "libconf_program_edges.so");
  if (shim.empty()) notes.push_back("programs: libconf_program_edges.so not found: frames compared without an edge mask");
  std::mutex mu;
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next++) < jobs.size();) {
      const Job& j = jobs[i];
      const ProgramSpec& p = *j.p;
      SideRun& s = *j.side;
      const std::string exe = findExe(cfg.dirs, j.exe);
      const std::string pdir = s.dir + "/" + p.name;
      std::error_code wec;  // this worker's own
      fs::create_directories(pdir, wec);
      std::vector<std::string> lost;
      std::string why;
      if (exe.empty()) {
        why = j.exe + " not found in the --program-dir directories (not built?)";
      } else {
        Env env = s.env;
        env.emplace_back("GL_COMPAT_HEADLESS", std::to_string(p.frames));
        env.emplace_back("GL_COMPAT_OUTPUT", pdir + "/f%d.png");
        env.emplace_back("GL_COMPAT_CLOCK_MS", std::to_string(p.clockMs));
        env.emplace_back("GL_COMPAT_INPUT", p.input);
        if (&s == &ours && !shim.empty()) {
          const char* pre = std::getenv("LD_PRELOAD");
          env.emplace_back("LD_PRELOAD", shim + (pre && *pre ? std::string(":") + pre : std::string()));
          env.emplace_back("CONF_EDGE_OUT", pdir + "/edge%d.bin");
        }
        const std::string log = pdir + "/log.txt";
        const ProcStatus st = runProcess(exe, {}, env, log, log, cfg.timeoutSeconds);
        if (!st.ok) why = "`" + exe + "` " + st.how + " (see " + log + ")";
        const std::string text = readAll(log);
        if (text.find("is not implemented") != std::string::npos) {
          std::lock_guard<std::mutex> g(mu);
          notes.push_back("program " + p.name + " (" + s.label + ") calls unimplemented entry points: see " + log);
        }
      }
      for (int f = 0; f < p.frames; ++f) {
        const std::string n = programCaseName(p, f);
        if (!cfg.only.empty() && !cfg.only.count(n)) continue;
        CaseInfo c;
        c.name = n, c.tags = p.tags;
        std::string err;
        const std::string png = pdir + "/f" + std::to_string(f) + ".png";
        std::lock_guard<std::mutex> g(mu);
        if (!why.empty()) {
          s.crashed[n] = why;
        } else if (!fs::exists(png, wec)) {
          s.crashed[n] = "the program wrote no frame " + std::to_string(f);
        } else if (!pngToRgba(png, s.dir + "/" + n + ".rgba", &c.width, &c.height, &err)) {
          s.crashed[n] = err;
        } else {
          s.done[n] = c;
          // The mask of the last frame that swapped, up to this one (a frame without a redisplay
          // shows the picture before it).
          for (int k = f; k >= 0 && &s == &ours; --k) {
            const std::string edge = pdir + "/edge" + std::to_string(k) + ".bin";
            if (!fs::exists(edge, wec)) continue;
            fs::copy_file(edge, s.dir + "/" + n + ".edge", fs::copy_options::overwrite_existing, wec);
            break;
          }
        }
      }
    }
  };
  std::vector<std::thread> workers(std::min<size_t>(2, std::max<size_t>(1, jobs.size())));
  for (auto& w : workers) w = std::thread(work);
  for (auto& w : workers) w.join();
  // A case's size is its frame's: ours when we wrote it, else the reference's.
  for (auto* list : {&ours.listed, &ref.listed})
    for (CaseInfo& c : *list) {
      const SideRun& a = ours.done.count(c.name) ? ours : ref;
      if (auto it = a.done.find(c.name); it != a.done.end()) c.width = it->second.width, c.height = it->second.height;
    }
  ours.info["programs"] = go.version;
  ref.info["programs"] = gc.version;
}

}  // namespace confrun
