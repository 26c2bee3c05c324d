// conformance/runner_compare.cpp — the bar, measured: which pixels a case drew, where the two
// sides may differ (the near-edge mask), and the metrics over the rest, through OpenImageIO's
// ImageBufAlgo::compare and absdiff; plus the PNGs (top-down for viewing) and the amplified diff.
//
// The bar (DESIGN.md "Conformance against OSMesa"): a pixel is drawn when either side differs
// from the sentinel clear colour. Outside the near-edge mask both sides must agree on drawn / not
// drawn, and where both drew every channel must be within max_diff (default 1/255). Under the
// mask anything goes, counted as edge_mismatches. Recorded values must match exactly (as doubles).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "Case.h"
#include "runner_common.h"

namespace confrun {
namespace {

using OIIO::ImageBuf;
using OIIO::ImageSpec;
using OIIO::TypeDesc;
namespace IBA = OIIO::ImageBufAlgo;

bool isDrawn(const unsigned char* p) {
  return p[0] != conf::kSentinel[0] || p[1] != conf::kSentinel[1] || p[2] != conf::kSentinel[2] ||
         p[3] != conf::kSentinel[3];
}

int maxChannelDiff(const unsigned char* a, const unsigned char* b) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

std::vector<unsigned char> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Wraps bottom-up RGBA8 rows; OIIO's y then equals GL's window y.
ImageBuf wrap(std::vector<unsigned char>& rgba, int w, int h, int channels = 4) {
  return ImageBuf(ImageSpec(w, h, channels, TypeDesc::UINT8), rgba.data());
}

}  // namespace

Image loadImage(const std::string& path, int w, int h) {
  Image img;
  img.rgba = readBytes(path);
  if (img.rgba.size() != size_t(w) * h * 4) return Image{};
  img.w = w;
  img.h = h;
  return img;
}

std::vector<unsigned char> loadMask(const std::string& path, int w, int h) {
  std::vector<unsigned char> m = readBytes(path);
  if (m.size() != size_t(w) * h) m.assign(size_t(w) * h, 0);  // no hook (reference stand-in): no mask
  return m;
}

Metrics compareImages(const Image& ours, const Image& other, const std::vector<unsigned char>& mask,
                      const Tolerance& tol) {
  Metrics m;
  if (!ours.ok() || !other.ok() || ours.w != other.w || ours.h != other.h) return m;
  m.valid = true;
  const int w = ours.w, h = ours.h;
  const size_t n = size_t(w) * h;
  // Copies holding only the pixels the channel bar applies to (drawn on both sides, outside the
  // mask); the rest is zero in both, so OIIO's counts and maxima cover exactly that set.
  std::vector<unsigned char> a(n * 4, 0), b(n * 4, 0);
  for (size_t i = 0; i < n; ++i) {
    const unsigned char* po = &ours.rgba[i * 4];
    const unsigned char* pt = &other.rgba[i * 4];
    const bool dO = isDrawn(po), dT = isDrawn(pt);
    m.drawnOurs += dO;
    m.drawnOther += dT;
    if (!dO && !dT) continue;
    ++m.drawn;
    const bool edge = mask[i] != 0;
    m.edgePixels += edge;
    if (dO != dT) {
      if (edge) {
        ++m.coverageMismatchEdge;
        ++m.edgeMismatches;
      } else {
        ++m.coverageMismatch;
      }
      continue;
    }
    const int d = maxChannelDiff(po, pt);
    m.maxDiffAll = std::max(m.maxDiffAll, d);
    if (edge) {
      if (d > 1) ++m.edgeMismatches;
      continue;
    }
    ++m.compared;
    m.meanDiff += d;
    std::copy(po, po + 4, &a[i * 4]);
    std::copy(pt, pt + 4, &b[i * 4]);
  }

  if (m.compared > 0) m.meanDiff /= double(m.compared);
  ImageBuf A = wrap(a, w, h), B = wrap(b, w, h);
  // Thresholds halfway between integer steps: an 8-bit difference of k is k/255 give or take
  // float rounding, so "> (k + 0.5)/255" counts exactly the differences above k.
  const IBA::CompareResults r =
      IBA::compare(A, B, float((tol.maxDiff + 0.5) / 255.0), float(0.5 / 255.0));
  m.overTolerance = long(r.nfail);
  m.differing = long(r.nwarn);
  m.maxDiff = int(std::lround(r.maxerror * 255.0));
  if (m.maxDiff > 0) {
    m.maxX = r.maxx;
    m.maxY = r.maxy;
  }
  m.over1 = tol.maxDiff == 1 ? m.overTolerance
                             : long(IBA::compare(A, B, float(1.5 / 255.0), float(0.5 / 255.0)).nfail);
  // OIIO's RMS is over all w*h*4 channel values; the zeros outside the set add no error, so the
  // mean squared error over the compared pixels is rms^2 * (w*h) / compared.
  if (m.compared > 0 && r.rms_error > 0) {
    const double mse = r.rms_error * r.rms_error * double(n) / double(m.compared);
    m.psnr = 10.0 * std::log10(1.0 / mse);
  }
  return m;
}

namespace {
// Recorded values are doubles printed with %.17g, so parsing them back is exact. They match when
// they are equal as doubles: NaN matches NaN, and 0 matches -0 (no GL program can tell them apart
// by comparison; demanding Mesa's sign of zero would mean copying its operation order).
bool sameValue(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char *ea = nullptr, *eb = nullptr;
  const double x = std::strtod(a.c_str(), &ea), y = std::strtod(b.c_str(), &eb);
  if (*ea || *eb || a.empty() || b.empty()) return false;
  return x == y || (std::isnan(x) && std::isnan(y));
}
}  // namespace

void compareValues(const CaseInfo& ours, const CaseInfo& other, const std::string& otherLabel, Metrics& m) {
  for (const auto& [k, v] : ours.values) {
    const auto it = std::find_if(other.values.begin(), other.values.end(), [&](const auto& kv) { return kv.first == k; });
    if (it == other.values.end())
      m.valueMismatches.push_back(k + ": ours=" + v + " " + otherLabel + "=(not recorded)");
    else if (!sameValue(it->second, v))
      m.valueMismatches.push_back(k + ": ours=" + v + " " + otherLabel + "=" + it->second);
  }
  for (const auto& [k, v] : other.values) {
    const bool inOurs =
        std::any_of(ours.values.begin(), ours.values.end(), [&](const auto& kv) { return kv.first == k; });
    if (!inOurs) m.valueMismatches.push_back(k + ": ours=(not recorded) " + otherLabel + "=" + v);
  }
}

bool meetsBar(const Metrics& m, const Tolerance& tol, std::vector<std::string>* reasons) {
  std::vector<std::string> r;
  if (!m.valid) r.push_back("images missing or of the wrong size");
  if (m.coverageMismatch > tol.maxCoverage)
    r.push_back(std::to_string(m.coverageMismatch) + " pixels drawn on one side only, off the edge mask" +
                (tol.maxCoverage ? " (allowed " + std::to_string(tol.maxCoverage) + ")" : ""));
  const long allowedOver =
      tol.maxOverFraction ? std::max(tol.maxOver, long(*tol.maxOverFraction * double(m.compared))) : tol.maxOver;
  if (tol.maxMean && m.meanDiff > *tol.maxMean)
    r.push_back("mean difference " + std::to_string(m.meanDiff) + "/255 above " + std::to_string(*tol.maxMean));
  if (tol.hardMax && m.maxDiff > *tol.hardMax)
    r.push_back("a pixel differs by " + std::to_string(m.maxDiff) + "/255, above " + std::to_string(*tol.hardMax));
  if (m.overTolerance > allowedOver)
    r.push_back(std::to_string(m.overTolerance) + " pixels differ by more than " + std::to_string(tol.maxDiff) +
                "/255 (max " + std::to_string(m.maxDiff) + " at " + std::to_string(m.maxX) + "," +
                std::to_string(m.maxY) + ")" + (allowedOver ? " (allowed " + std::to_string(allowedOver) + ")" : ""));
  if (tol.minPsnr && m.psnr && *m.psnr < *tol.minPsnr)
    r.push_back("PSNR " + std::to_string(*m.psnr) + " below " + std::to_string(*tol.minPsnr));
  for (const auto& v : m.valueMismatches) r.push_back("value " + v);
  if (reasons) *reasons = r;
  return r.empty();
}

int maxDiffBothDrawn(const Image& a, const Image& b) {
  if (!a.ok() || !b.ok() || a.w != b.w || a.h != b.h) return -1;
  int d = 0;
  for (size_t i = 0; i < size_t(a.w) * a.h; ++i)
    if (isDrawn(&a.rgba[i * 4]) && isDrawn(&b.rgba[i * 4])) d = std::max(d, maxChannelDiff(&a.rgba[i * 4], &b.rgba[i * 4]));
  return d;
}

namespace {
bool writeFlipped(ImageBuf& src, const std::string& path, std::string* err) {
  ImageBuf top = IBA::flip(src);  // bottom-up rows -> top-down, as images are viewed
  if (top.has_error() || !top.write(path)) {
    if (err) *err = top.geterror();
    return false;
  }
  return true;
}
}  // namespace

bool writePng(const Image& img, const std::string& path, std::string* err) {
  if (!img.ok()) return false;
  std::vector<unsigned char> copy = img.rgba;
  ImageBuf buf = wrap(copy, img.w, img.h);
  return writeFlipped(buf, path, err);
}

bool writeDiffPng(const Image& ours, const Image& other, const std::vector<unsigned char>& mask,
                  const Tolerance& tol, const std::string& path, std::string* err) {
  if (!ours.ok() || !other.ok() || ours.w != other.w || ours.h != other.h) return false;
  const int w = ours.w, h = ours.h;
  const size_t n = size_t(w) * h;
  std::vector<unsigned char> a = ours.rgba, b = other.rgba;
  ImageBuf A = wrap(a, w, h), B = wrap(b, w, h);
  ImageBuf D = IBA::absdiff(A, B);
  std::vector<unsigned char> d(n * 4);
  if (D.has_error() || !D.get_pixels(D.roi(), TypeDesc::UINT8, d.data())) {
    if (err) *err = D.geterror();
    return false;
  }
  // RGB: |diff| x 32, clamped (an alpha difference shows in all three). Off the mask, pixels that
  // break the bar are magenta; under the mask, pixels that differ beyond 1 (or in coverage) are a
  // solid blue: forgiven, and told apart from both.
  std::vector<unsigned char> out(n * 3, 0);
  for (size_t i = 0; i < n; ++i) {
    const unsigned char* po = &ours.rgba[i * 4];
    const unsigned char* pt = &other.rgba[i * 4];
    const bool dO = isDrawn(po), dT = isDrawn(pt), edge = mask[i] != 0;
    unsigned char* q = &out[i * 3];
    for (int c = 0; c < 3; ++c) q[c] = (unsigned char)std::min(255, 32 * std::max<int>(d[i * 4 + c], d[i * 4 + 3]));
    const int md = maxChannelDiff(po, pt);
    if (!edge && (dO != dT || (dO && dT && md > tol.maxDiff))) {
      q[0] = 255, q[1] = 0, q[2] = 255;
    } else if (edge && (dO != dT || md > 1)) {
      q[0] = 40, q[1] = 90, q[2] = 220;
    }
  }
  ImageBuf O = wrap(out, w, h, 3);
  return writeFlipped(O, path, err);
}

}  // namespace confrun
