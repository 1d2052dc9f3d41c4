// compareFrames: classifies every pixel once (pixelMeasures) for the report and the diff image.
#include "app/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace frep {
namespace {

bool hitAt(const Frame& f, int x, int y) {
  return f.hit[static_cast<size_t>(y) * f.width + x] > 0.5f;
}

// A disagreeing pixel lies on a silhouette when, in either image, its 8 neighbours (the pixel
// itself left out) include both hit and miss pixels: the outline passes beside it. A hole or a
// speck in a uniform neighbourhood is not on a silhouette, however it looks in the other image.
bool onSilhouette(const Frame& a, const Frame& b, int x, int y) {
  for (const Frame* f : {&a, &b}) {
    bool seenHit = false, seenMiss = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= a.width || ny >= a.height) continue;
        (hitAt(*f, nx, ny) ? seenHit : seenMiss) = true;
      }
    if (seenHit && seenMiss) return true;
  }
  return false;
}

double angleDeg(const float* p, const float* q) {
  if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) return 0.0;
  double cx = p[1] * q[2] - p[2] * q[1], cy = p[2] * q[0] - p[0] * q[2],
         cz = p[0] * q[1] - p[1] * q[0];
  double d = p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  double s = std::sqrt(cx * cx + cy * cy + cz * cz);
  if (s == 0 && d == 0) return 180.0;  // one normal is zero, the other not
  return std::atan2(s, d) * 180.0 / M_PI;
}

struct Measures {
  bool maskDiff = false, silhouette = false, bothHit = false, nonFinite = false;
  double depthRel = 0, normalDeg = 0, color = 0;
};

Measures pixelMeasures(const Frame& a, const Frame& b, int x, int y) {
  Measures m;
  size_t i = static_cast<size_t>(y) * a.width + x;
  bool ha = a.hit[i] > 0.5f, hb = b.hit[i] > 0.5f;
  for (int k = 0; k < 3; ++k) {
    double d = std::fabs(double(a.color[4 * i + k]) - b.color[4 * i + k]);
    m.color = std::max(m.color, std::isfinite(d) ? d : INFINITY);
  }
  if (ha != hb) {
    m.maskDiff = true;
    m.silhouette = onSilhouette(a, b, x, y);
    return m;
  }
  if (!ha) return m;
  m.bothHit = true;
  double da = a.depth[i], db = b.depth[i];
  const float* na = &a.normal[3 * i];
  const float* nb = &b.normal[3 * i];
  bool finite = std::isfinite(da) && std::isfinite(db);
  for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(na[k]) && std::isfinite(nb[k]);
  if (!finite) {
    m.nonFinite = true;
    m.depthRel = m.normalDeg = INFINITY;
    return m;
  }
  double scale = std::max({std::fabs(da), std::fabs(db), 1e-30});
  m.depthRel = std::fabs(da - db) / scale;
  m.normalDeg = angleDeg(na, nb);
  return m;
}

void keepWorst(Worst& w, double v, int x, int y) {
  if (w.x < 0 || v > w.value) w = {v, x, y};
}

bool shareOk(long over, long total, double frac) {
  return total == 0 ||
         static_cast<double>(total - over) >= frac * static_cast<double>(total) - 1e-9;
}

void checkSameSize(const Frame& a, const Frame& b) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("images differ in size: " + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                                std::to_string(b.height));
}

}  // namespace

CompareResult compareFrames(const Frame& a, const Frame& b, const CompareThresholds& t) {
  checkSameSize(a, b);
  CompareResult r;
  r.width = a.width;
  r.height = a.height;
  r.pixels = static_cast<long>(a.pixels());
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      Measures m = pixelMeasures(a, b, x, y);
      keepWorst(r.color, m.color, x, y);
      if (m.color > t.maxColor) ++r.colorOver;
      if (m.maskDiff) {
        ++r.maskDiff;
        if (m.silhouette)
          ++r.maskDiffSilhouette;
        else if (r.maskInterior.x < 0)
          r.maskInterior = {1, x, y};
        continue;
      }
      if (!m.bothHit) continue;
      ++r.bothHit;
      if (m.nonFinite) ++r.nonFinite;
      keepWorst(r.depth, m.depthRel, x, y);
      keepWorst(r.normal, m.normalDeg, x, y);
      if (!(m.depthRel <= t.maxDepthRel)) ++r.depthOver;
      if (!(m.normalDeg <= t.maxNormalDeg)) ++r.normalOver;
    }
  r.maskOk = r.maskDiff <= t.maxMaskFrac * r.pixels + 1e-9 &&
             (!t.maskOnlySilhouette || r.maskDiffSilhouette == r.maskDiff);
  r.depthOk = shareOk(r.depthOver, r.bothHit, t.depthFrac);
  r.normalOk = shareOk(r.normalOver, r.bothHit, t.normalFrac);
  r.colorOk = shareOk(r.colorOver, r.pixels, t.colorFrac);
  return r;
}

std::string formatReport(const CompareResult& r, const CompareThresholds& t) {
  auto pct = [](long n, long d) { return d ? 100.0 * n / d : 0.0; };
  auto at = [](const Worst& w) {
    char b[48];
    if (w.x < 0) return std::string("-");
    std::snprintf(b, sizeof b, "(%d,%d)", w.x, w.y);
    return std::string(b);
  };
  auto ok = [](bool b) { return b ? "ok" : "OVER"; };
  char buf[512];
  std::ostringstream o;
  std::snprintf(buf, sizeof buf, "pixels   %dx%d, hit in both: %ld (%.2f%%)\n", r.width, r.height,
                r.bothHit, pct(r.bothHit, r.pixels));
  o << buf;
  std::snprintf(
      buf, sizeof buf,
      "mask     %ld disagree (%.4f%% of pixels, limit %.4f%%), %ld on silhouettes%s  %s\n",
      r.maskDiff, pct(r.maskDiff, r.pixels), 100 * t.maxMaskFrac, r.maskDiffSilhouette,
      r.maskInterior.x < 0 ? "" : (", first interior one at " + at(r.maskInterior)).c_str(),
      ok(r.maskOk));
  o << buf;
  std::snprintf(buf, sizeof buf,
                "depth    %.4f%% of hit pixels over rel %g (allowed %.4f%%), max %.3g at %s  %s\n",
                pct(r.depthOver, r.bothHit), t.maxDepthRel, 100 * (1 - t.depthFrac), r.depth.value,
                at(r.depth).c_str(), ok(r.depthOk));
  o << buf;
  std::snprintf(
      buf, sizeof buf,
      "normal   %.4f%% of hit pixels over %g deg (allowed %.4f%%), max %.3g deg at %s  %s\n",
      pct(r.normalOver, r.bothHit), t.maxNormalDeg, 100 * (1 - t.normalFrac), r.normal.value,
      at(r.normal).c_str(), ok(r.normalOk));
  o << buf;
  std::snprintf(buf, sizeof buf,
                "color    %.4f%% of pixels over %g (allowed %.4f%%), max %.3g at %s  %s\n",
                pct(r.colorOver, r.pixels), t.maxColor, 100 * (1 - t.colorFrac), r.color.value,
                at(r.color).c_str(), ok(r.colorOk));
  o << buf;
  if (r.nonFinite)
    o << "nonfinite " << r.nonFinite << " hit pixels with non-finite depth or normal\n";
  o << (r.pass() ? "PASS" : "FAIL") << "\n";
  return o.str();
}

Frame diffImage(const Frame& a, const Frame& b, const CompareThresholds& t) {
  checkSameSize(a, b);
  Frame d;
  d.resize(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      size_t i = static_cast<size_t>(y) * a.width + x;
      Measures m = pixelMeasures(a, b, x, y);
      float g =
          0.3f * (0.3f * a.color[4 * i] + 0.59f * a.color[4 * i + 1] + 0.11f * a.color[4 * i + 2]);
      float c[3] = {g, g, g};
      auto set = [&](float r, float gr, float bl) { c[0] = r, c[1] = gr, c[2] = bl; };
      if (m.maskDiff)
        set(1, m.silhouette ? 1.f : 0.f, 0);
      else if (m.bothHit && !(m.depthRel <= t.maxDepthRel))
        set(0, 0.3f, 1);
      else if (m.bothHit && !(m.normalDeg <= t.maxNormalDeg))
        set(0, 1, 0);
      else if (m.color > t.maxColor)
        set(1, 0, 1);
      for (int k = 0; k < 3; ++k) d.color[4 * i + k] = c[k];
      d.color[4 * i + 3] = 1;
      d.hit[i] = m.maskDiff ? 1.f : 0.f;
    }
  return d;
}

}  // namespace frep
