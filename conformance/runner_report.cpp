// conformance/runner_report.cpp — the conf_runner's inputs and outputs in text: the tolerance
// manifest and expected-failure list (parsing, strict: a typo must not loosen the bar),
// summary.json (machine-read, fixed shape) and report.html (ours / reference / amplified diff
// for every case, failures first).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "runner_common.h"

namespace confrun {
namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool parseLong(const std::string& s, long& out) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end || v < 0) return false;
  out = v;
  return true;
}

// ---- JSON ---------------------------------------------------------------------------------------
std::string jstr(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      case '\r': o += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          o += buf;
        } else {
          o += char(c);
        }
    }
  }
  return o + "\"";
}
std::string jnum(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string jopt(const std::optional<std::string>& v) { return v ? jstr(*v) : "null"; }
std::string jlist(const std::vector<std::string>& v) {
  std::string o = "[";
  for (size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + jstr(v[i]);
  return o + "]";
}

std::string metricsJson(const Metrics& m, const std::string& otherLabel) {
  std::ostringstream o;
  o << "\"drawn\": " << m.drawn << ", \"drawn_ours\": " << m.drawnOurs << ", \"drawn_" << otherLabel
    << "\": " << m.drawnOther << ", \"edge_pixels\": " << m.edgePixels << ", \"compared\": " << m.compared
    << ", \"coverage_mismatch\": " << m.coverageMismatch << ", \"coverage_mismatch_edge\": "
    << m.coverageMismatchEdge << ", \"edge_mismatches\": " << m.edgeMismatches << ", \"max_diff\": " << m.maxDiff
    << ", \"max_at\": ";
  if (m.maxX >= 0)
    o << "[" << m.maxX << ", " << m.maxY << "]";
  else
    o << "null";
  o << ", \"over_1\": " << m.over1 << ", \"over_tolerance\": " << m.overTolerance
    << ", \"differing\": " << m.differing << ", \"mean_diff\": " << jnum(m.meanDiff) << ", \"psnr\": " << (m.psnr ? jnum(*m.psnr) : "null")
    << ", \"max_diff_all\": " << m.maxDiffAll << ", \"value_mismatches\": " << jlist(m.valueMismatches);
  return o.str();
}

std::vector<std::string> splitTags(const std::string& t) { return words(t); }

// ---- HTML ---------------------------------------------------------------------------------------
std::string h(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string img(const std::string& src, int w, int h, const std::string& title) {
  // Small cases scaled up by an integer factor, large ones down to 256: pixels stay square.
  const int big = std::max(w, h);
  double k = big <= 256 ? double(std::max(1, 256 / big)) : 256.0 / big;
  char buf[64];
  std::snprintf(buf, sizeof buf, "width=\"%d\" height=\"%d\"", int(w * k + 0.5), int(h * k + 0.5));
  return "<a href=\"" + ::confrun::h(src) + "\"><img src=\"" + ::confrun::h(src) + "\" " + buf + " title=\"" +
         ::confrun::h(title) + "\" loading=\"lazy\"></a>";
}

std::string fmtPsnr(const std::optional<double>& p) {
  if (!p) return "&infin;";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f dB", *p);
  return buf;
}

std::string infoBlock(const SideRun* s, const char* title) {
  if (!s) return "";
  std::string o = "<div class=\"side\"><b>" + h(title) + "</b> <code>" + h(s->exe) + "</code><br>";
  auto get = [&](const char* k) {
    auto it = s->info.find(k);
    return it != s->info.end() && it->second ? *it->second : std::string("?");
  };
  o += "renderer: <b>" + h(get("renderer")) + "</b><br>version: " + h(get("version")) + "<br>vendor: " +
       h(get("vendor")) + "<br>env:";
  for (const auto& [k, v] : s->info)
    if (k.rfind("env.", 0) == 0) o += " <code>" + h(k.substr(4)) + "=" + (v ? h(*v) : "<i>unset</i>") + "</code>";
  for (const auto& [k, v] : s->env) o += " <code>" + h(k) + "=" + h(v) + "</code>";
  if (s->restarts) o += "<br><span class=\"bad\">restarted " + std::to_string(s->restarts) + " times after crashes</span>";
  for (const auto& p : s->problems) o += "<br><span class=\"bad\">" + h(p) + "</span>";
  return o + "</div>\n";
}

std::string metricsHtml(const Metrics& m) {
  if (!m.valid) return "<i>no images</i>";
  std::ostringstream o;
  o << "max diff <b>" << m.maxDiff << "</b>";
  if (m.maxX >= 0) o << " at (" << m.maxX << "," << m.maxY << ")";
  o << "<br>&gt;1/255: <b>" << m.over1 << "</b> px";
  o << "<br>coverage: <b>" << m.coverageMismatch << "</b> off mask, " << m.coverageMismatchEdge << " on";
  o << "<br>PSNR " << fmtPsnr(m.psnr) << "<br>drawn " << m.drawnOurs << " / " << m.drawnOther
    << "<br>edge px " << m.edgePixels << ", mismatched " << m.edgeMismatches << " (max " << m.maxDiffAll << ")";
  for (const auto& v : m.valueMismatches) o << "<br><span class=\"bad\">" << h(v) << "</span>";
  return o.str();
}

}  // namespace

int statusRank(const std::string& s) {
  if (s == "crash") return 0;
  if (s == "missing") return 1;
  if (s == "fail") return 2;
  if (s == "xpass") return 3;
  if (s == "xfail") return 4;
  return 5;
}

Manifests loadManifests(const std::string& tolPath, const std::string& xfailPath, std::string* err) {
  Manifests out;
  std::ostringstream errors;
  {
    std::ifstream in(tolPath);
    if (!in) errors << "cannot read " << tolPath << "\n";
    std::string line, pendingComment;
    for (int no = 1; std::getline(in, line); ++no) {
      const std::string t = trim(line);
      if (t.empty()) {
        pendingComment.clear();
        continue;
      }
      if (t[0] == '#') {
        pendingComment += (pendingComment.empty() ? "" : " ") + trim(t.substr(1));
        continue;
      }
      const size_t hash = t.find('#');
      const std::vector<std::string> w = words(t.substr(0, hash));
      std::string reason = hash == std::string::npos ? pendingComment : trim(t.substr(hash + 1));
      pendingComment.clear();
      Tolerance tol;
      tol.line = t + (hash == std::string::npos && !reason.empty() ? "  # " + reason : "");
      const std::string where = tolPath + ":" + std::to_string(no) + ": ";
      if (w.size() < 2) {
        errors << where << "expected `NAME key=value ...`\n";
        continue;
      }
      if (reason.empty()) errors << where << w[0] << ": say why (a # comment on or above the line)\n";
      for (size_t i = 1; i < w.size(); ++i) {
        const size_t eq = w[i].find('=');
        const std::string k = w[i].substr(0, eq), v = eq == std::string::npos ? "" : w[i].substr(eq + 1);
        long n = 0;
        if (k == "max_diff" && parseLong(v, n) && n <= 255) {
          tol.maxDiff = int(n);
        } else if (k == "max_over" && parseLong(v, n)) {
          tol.maxOver = n;
        } else if (k == "max_coverage" && parseLong(v, n)) {
          tol.maxCoverage = n;
        } else if (k == "min_psnr" && !v.empty()) {
          tol.minPsnr = std::atof(v.c_str());
        } else {
          errors << where << "unknown or bad setting `" << w[i]
                 << "` (max_diff=N, max_over=N, max_coverage=N, min_psnr=X)\n";
        }
      }
      if (!out.tolerances.emplace(w[0], tol).second) errors << where << w[0] << " listed twice\n";
    }
  }
  {
    std::ifstream in(xfailPath);
    if (!in) errors << "cannot read " << xfailPath << "\n";
    std::string line;
    for (int no = 1; std::getline(in, line); ++no) {
      const std::string t = trim(line);
      if (t.empty() || t[0] == '#') continue;
      const std::string where = xfailPath + ":" + std::to_string(no) + ": ";
      const size_t sp = t.find_first_of(" \t");
      const std::string name = t.substr(0, sp);
      const std::string rest = sp == std::string::npos ? "" : t.substr(sp);
      XFail x;
      x.line = t;
      const size_t m = rest.find("measured:"), r = rest.find("reason:");
      if (r == std::string::npos || trim(rest.substr(r + 7)).empty()) {
        errors << where << name << ": an expected failure names its reason (`NAME  measured: ...  reason: ...`)\n";
        continue;
      }
      x.reason = trim(rest.substr(r + 7));
      if (m != std::string::npos && m < r) x.measured = trim(rest.substr(m + 9, r - m - 9));
      if (!out.xfail.emplace(name, x).second) errors << where << name << " listed twice\n";
    }
  }
  if (err) *err = errors.str();
  return out;
}

void writeSummaryJson(const std::string& path, const std::vector<CaseResult>& results, const RunInfo& run,
                      const Env& refEnv) {
  long passed = 0, failed = 0, xfailed = 0;
  std::map<std::string, long> tags;
  for (const auto& r : results) {
    if (r.status == "pass" || r.status == "xpass") ++passed;
    else if (r.status == "xfail") ++xfailed;
    else ++failed;
    for (const auto& t : splitTags(r.tags)) ++tags[t];
  }
  std::ofstream o(path, std::ios::trunc);
  o << "{\n  \"cases\": " << results.size() << ",\n  \"passed\": " << passed << ",\n  \"failed\": " << failed
    << ",\n  \"expected_failures\": " << xfailed << ",\n  \"tags\": {";
  bool first = true;
  for (const auto& [t, n] : tags) {
    o << (first ? "" : ", ") << jstr(t) << ": " << n;
    first = false;
  }
  o << "},\n  \"reference\": {";
  {
    auto get = [&](const char* k) -> std::optional<std::string> {
      if (!run.ref) return std::nullopt;
      auto it = run.ref->info.find(k);
      return it == run.ref->info.end() ? std::nullopt : it->second;
    };
    o << "\"renderer\": " << jopt(get("renderer")) << ", \"version\": " << jopt(get("version")) << ", \"env\": {";
    std::map<std::string, std::optional<std::string>> env;
    if (run.ref)
      for (const auto& [k, v] : run.ref->info)
        if (k.rfind("env.", 0) == 0) env[k.substr(4)] = v;
    for (const auto& [k, v] : refEnv) env[k] = v;
    first = true;
    for (const auto& [k, v] : env) {
      o << (first ? "" : ", ") << jstr(k) << ": " << jopt(v);
      first = false;
    }
    o << "}}";
  }
  o << ",\n  \"results\": [";
  for (size_t i = 0; i < results.size(); ++i) {
    const CaseResult& r = results[i];
    o << (i ? "," : "") << "\n    {\"name\": " << jstr(r.name) << ", \"tags\": " << jlist(splitTags(r.tags))
      << ", \"status\": " << jstr(r.status) << ", \"metrics\": {" << metricsJson(r.metrics, "ref")
      << ", \"reasons\": " << jlist(r.reasons);
    if (r.tolerance) o << ", \"tolerance\": " << jstr(r.tolerance->line);
    if (r.xfail) o << ", \"expected_failure\": " << jstr(r.xfail->reason);
    if (!r.opinions.empty()) {
      o << ", \"opinions\": {";
      bool f = true;
      for (const auto& [name, op] : r.opinions) {
        o << (f ? "" : ", ") << jstr(name) << ": {\"status\": " << jstr(op.status);
        if (op.vsOurs.valid) o << ", " << metricsJson(op.vsOurs, "opinion");
        o << ", \"ref_max_diff\": " << op.refMaxDiff;
        if (!op.note.empty()) o << ", \"note\": " << jstr(op.note);
        o << "}";
        f = false;
      }
      o << "}";
    }
    o << "}}";
  }
  o << "\n  ]\n}\n";
}

void writeHtml(const std::string& path, const std::vector<CaseResult>& results, const RunInfo& run) {
  std::vector<const CaseResult*> sorted;
  for (const auto& r : results) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(), [](const CaseResult* a, const CaseResult* b) {
    return statusRank(a->status) < statusRank(b->status);
  });
  std::map<std::string, long> counts;
  for (const auto& r : results) ++counts[r.status];

  std::ofstream o(path, std::ios::trunc);
  o << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>gl_compat conformance</title>\n<style>\n"
       "body{font:13px sans-serif;margin:1em}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
       "padding:4px;vertical-align:top}th{background:#eee;position:sticky;top:0}img{image-rendering:pixelated;"
       "background:#888}.side{display:inline-block;vertical-align:top;margin:0 2em .5em 0}code{font-size:12px}"
       ".bad{color:#b00}.st{font-weight:bold;text-transform:uppercase}.pass{color:#080}.fail,.crash{color:#c00}"
       ".missing{color:#c60}.xfail{color:#886}.xpass{color:#06c}tr.pass-row.hide{display:none}"
       ".small{font-size:11px;color:#555}\n</style></head><body>\n<h1>gl_compat conformance</h1>\n";
  o << "<p>" << h(run.started) << " &middot; " << results.size() << " cases &middot;";
  for (const char* s : {"pass", "fail", "crash", "missing", "xfail", "xpass"})
    if (counts[s]) o << " <span class=\"" << s << "\">" << counts[s] << " " << s << "</span>";
  char secs[32];
  std::snprintf(secs, sizeof secs, "%.1f", run.seconds);
  o << " &middot; " << secs << " s &middot; output <code>" << h(run.outDir) << "</code></p>\n";
  o << infoBlock(run.ref, "Reference (gates)") << infoBlock(run.ours, "Ours");
  for (const SideRun* s : run.opinions) o << infoBlock(s, ("Second opinion: " + s->label).c_str());
  o << "<p class=\"small\">The bar: over the pixels a case draws (either side differs from the sentinel "
       "clear colour), outside the near-edge mask (pixel centres within 1/256 px of an edge of a triangle we "
       "rasterized, unless its vertices lie on the 1/256 grid) both sides agree on drawn / not drawn and every "
       "channel is within 1/255 (or the case's tolerance); recorded values match exactly. Images are top-down. "
       "Diff: |ours &minus; ref| &times; 32; <span style=\"color:#f0f\">magenta</span> = breaks the bar; <span "
       "style=\"color:#285adc\">blue</span> = differs under the edge mask (forgiven). Second opinions are compared against ours and never "
       "gate.</p>\n<label><input type=\"checkbox\" id=\"hp\" onchange=\"for(const r of document.querySelectorAll("
       "'tr.pass-row'))r.classList.toggle('hide',this.checked)\"> hide passing cases</label>\n";
  o << "<table>\n<tr><th>case</th><th>status</th><th>metrics (ours vs ref)</th><th>ours</th><th>reference</th>"
       "<th>diff</th>";
  for (const SideRun* s : run.opinions) o << "<th>" << h(s->label) << "</th><th>" << h(s->label) << " vs ours</th>";
  o << "</tr>\n";
  for (const CaseResult* r : sorted) {
    const bool passing = r->status == "pass";
    o << "<tr id=\"" << h(r->name) << "\"" << (passing ? " class=\"pass-row\"" : "") << "><td><b>" << h(r->name)
      << "</b><br><span class=\"small\">" << h(r->tags) << "<br>" << r->width << "&times;" << r->height
      << "</span></td><td><span class=\"st " << h(r->status) << "\">" << h(r->status) << "</span>";
    for (const auto& why : r->reasons) o << "<br><span class=\"small bad\">" << h(why) << "</span>";
    if (r->xfail) o << "<br><span class=\"small\">expected: " << h(r->xfail->reason) << "</span>";
    if (r->tolerance) o << "<br><span class=\"small\">tolerance: " << h(r->tolerance->line) << "</span>";
    o << "</td><td class=\"small\">" << metricsHtml(r->metrics) << "</td>";
    const std::string base = "png/" + r->name;
    // A cell per image; a side that crashed or lacks the case has none.
    auto cell = [&](const std::string& src, const std::string& title) {
      if (!std::filesystem::exists(run.outDir + "/" + src)) return std::string("<i>none</i>");
      return img(src, r->width, r->height, title);
    };
    o << "<td>" << cell(base + "_ours.png", "ours") << "</td><td>" << cell(base + "_ref.png", "reference")
      << "</td><td>" << cell(base + "_diff.png", "diff") << "</td>";
    for (const SideRun* s : run.opinions) {
      auto it = r->opinions.find(s->label);
      if (it == r->opinions.end() || !it->second.vsOurs.valid) {
        o << "<td colspan=\"2\" class=\"small\">" << (it == r->opinions.end() ? "" : h(it->second.note)) << "</td>";
        continue;
      }
      const OpinionResult& op = it->second;
      o << "<td>" << img(base + "_" + s->label + ".png", r->width, r->height, s->label) << "</td><td>"
        << img(base + "_" + s->label + "_diff.png", r->width, r->height, s->label + " vs ours")
        << "<br><span class=\"small\"><span class=\"" << h(op.status) << "\">" << h(op.status) << "</span> max "
        << op.vsOurs.maxDiff << ", &gt;1: " << op.vsOurs.over1 << ", cov " << op.vsOurs.coverageMismatch
        << "<br>vs ref: max " << op.refMaxDiff << "</span></td>";
    }
    o << "</tr>\n";
  }
  o << "</table>\n</body></html>\n";
}

}  // namespace confrun
