// An independent C++ transcription of the Virtual Shikki scene of
// shared/reference/benchmark-models.md §2 (R_or/R_and/R_sub with ALPHA = 0, the hfLib
// primitive formulas of hflib.md), written from the formulas there, not from the .hf file.
#pragma once

#include <cmath>

namespace frep_test::shikki {

inline double ror(double a, double b) { return a + b + std::sqrt(a * a + b * b); }
inline double rand_(double a, double b) { return a + b - std::sqrt(a * a + b * b); }
inline double rsub(double a, double b) { return a - b - std::sqrt(a * a + b * b); }
inline double p4(double t) { return t * t * t * t; }
inline double sq(double t) { return t * t; }

struct P {
  double x, y, z;
};

inline double sph(P p, P c, double r) {
  return r * r - sq(p.x - c.x) - sq(p.y - c.y) - sq(p.z - c.z);
}
inline double cylY(P p, P c, double r) { return r * r - sq(p.x - c.x) - sq(p.z - c.z); }
inline double cylX(P p, P c, double r) { return r * r - sq(p.y - c.y) - sq(p.z - c.z); }
inline double ellCylY(P p, P c, double a, double b) {
  return 1 - sq((p.x - c.x) / a) - sq((p.z - c.z) / b);
}
inline double ell(P p, P c, double a, double b, double cc) {
  return 1 - sq((p.x - c.x) / a) - sq((p.y - c.y) / b) - sq((p.z - c.z) / cc);
}
inline double torY(P p, P c, double R, double r0) {
  double X = p.x - c.x, Y = p.y - c.y, Z = p.z - c.z;
  return r0 * r0 - X * X - Y * Y - Z * Z - R * R + 2 * R * std::sqrt(X * X + Z * Z);
}
inline double blk(P p, P v, double dx, double dy, double dz) {
  double xt = (p.x - v.x) * (v.x + dx - p.x), yt = (p.y - v.y) * (v.y + dy - p.y),
         zt = (p.z - v.z) * (v.z + dz - p.z);
  return rand_(rand_(xt, yt), zt);
}
inline double blend(double f1, double f2, double a0, double a1, double a2, bool uni) {
  double base = uni ? ror(f1, f2) : rand_(f1, f2);
  return base + a0 / (1 + sq(f1 / a1) + sq(f2 / a2));
}

inline double cup(double x, double y, double z) {
  P p{x, y, z};
  double bowl = rsub(rsub(sph(p, {0, 3.5, 0}, 5.76), sph(p, {0, 3.5, 0}, 5.56)), y);
  double slab = rand_(-y - 1.95, y + 2.6);
  double cone0 = 0.0625 * sq(y - 5.4) - x * x - z * z;
  double cone1 = 0.0625 * sq(y - 4.2) - x * x - z * z;
  double leg = rsub(rand_(cone0, slab), cone1);
  return ror(bowl, leg);
}

inline double table(double x, double y, double z) {
  double X = 2 * x, Y = 2 * y, Z = 2 * z;
  P p{X, Y, Z};
  P o{0, 0, 0};
  double top = rand_(
      rand_(blend(ellCylY(p, o, 19.9, 55), ellCylY(p, o, 65, 12.2), -0.05, 1, 1, false), Y + 1),
      -Y);
  double hollow =
      rand_(blend(ellCylY(p, o, 19.4, 55), ellCylY(p, o, 65, 11.7), -0.05, 1, 1, false), Y + 0.5);
  double zs = rand_(Z + 10.75, 10.75 - Z), ys = rand_(-0.9 - Y, Y + 3.7);
  double rleg = rand_((Y + 1) / 2.7 + (X - 15) / 0.3,
                      rand_(-(Y + 1) / 2.7 - (X - 15.8) / 0.7, rand_(zs, ys)));
  double lleg = rand_((Y + 1) / 2.7 - (X - 15) / 0.3,
                      rand_(-(Y + 1) / 2.7 + (X + 15.8) / 0.7, rand_(zs, ys)));
  return ror(ror(rsub(top, hollow), rleg), lleg);
}

inline double stand(double x, double y, double z) {
  double X = x / 1.4 + 6.5, Y = y / 1.4 + 6.5, Z = z / 1.4 + 6.5, k = 0.5 / 1.4;
  P p{X, Y, Z};
  double block = blk(p, {0, 0, 0}, 11.5, 9.7, 11.5);
  block = rand_(block, -k * (X - 11.5) - (Y - 9.2));
  block = rand_(block, k * X - (Y - 9.2));
  block = rand_(block, -k * (Z - 11.5) - (Y - 9.2));
  block = rand_(block, k * Z - (Y - 9.2));
  double hole1 = ror(1 - p4((X - 5.75) / 4) - p4((Y - 4.2) / 2.3),
                     1 - p4((X - 5.75) / 3.2) - p4((Y - 4.2) / 3));
  double hole2 = ror(1 - p4((Y - 4.2) / 2.3) - p4((Z - 5.75) / 4),
                     1 - p4((Y - 4.2) / 3.2) - p4((Z - 5.75) / 3));
  double dish =
      rand_(rsub(sph(p, {5.75, 11, 5.7}, 2.5), sph(p, {5.75, 12.44, 5.7}, 2.525)), 11.3 - Y);
  double inner = blk(p, {0.5, -1, 0.5}, 10.5, 10.2, 10.5);
  return rsub(rsub(rsub(ror(dish, block), hole1), hole2), inner);
}

inline void rotZ(double u, double v, double w, double th, double& xa, double& ya, double& za) {
  xa = u * std::cos(th) + v * std::sin(th);
  ya = v * std::cos(th) - u * std::sin(th);
  za = w;
}

inline double sakepot(double x, double y, double z) {
  double X = x - 3, Y = y + 3, Z = z;
  P p{X, Y, Z};
  double body0 = blend(
      blend(sph(p, {0, -0.5, 0}, 5.5), rand_(cylY(p, {0, -0.5, 0}, 3.2), -3 - Y), 0.05, 1, 1, true),
      Y + 5.4, -0.4, 1, 1, false);
  double body1 = ror(body0, rand_(cylY(p, {0, -0.5, 0}, 5.5), Y + 0.5));
  double clip = sph(p, {0, -18.5, 0}, 20);
  double b = Y + 0.5;
  double w1 = body1 * body1 + clip * clip;
  double w2 = b > 0 ? b * b : 0;
  double body = rand_(body1, clip) - 1000 * (1 - w1 / (w1 + 0.1 * w2));
  double lid = rand_(sph(p, {0, -5.2, 0}, 7), Y - 1.1);
  double knob = rsub(ror(ell(p, {0, 2.2, 0}, 0.8, 0.4, 0.8),
                         rand_(rand_(cylY(p, {0, 2.2, 0}, 0.8), Y - 1.1), 2.2 - Y)),
                     torY(p, {0, 1.6, 0}, 1.1, 0.7));
  double pot = ror(body, ror(lid, knob));
  double ears =
      ror(ell(p, {4.6, 1.3, 0}, 0.15, 1.6, 0.75), ell(p, {-4.6, 1.3, 0}, 0.15, 1.6, 0.75));
  double earhole = cylX(p, {0, 1.9, 0}, 0.15);
  double handle = rand_(rand_(rsub(1 - p4(X / 4.45) - p4((Y - 1.6) / 9.4) - p4(Z / 10),
                                   1 - p4(X / 4.15) - p4((Y - 1.6) / 9.1) - p4(Z / 9.7)),
                              0.64 - Z * Z),
                        1 - p4(X / 10) - p4((Y - 11) / 9.7) - p4(Z / 1.2));
  double xa, ya, za, xb, yb, zb;
  rotZ(X + 5.6, Y + 0.2, Z, -3.14 / 20, xa, ya, za);
  double xp = xa - 5.6, yp = ya - 0.2, zp = za;
  double sp = 1 - xa * xa / 100 - ya * ya / 1.96 - za * za / 0.9025;
  rotZ(X + 3, Y + 4.1, Z, 3.14 / 10, xb, yb, zb);
  double el = rand_(1 - xb * xb / 6.25 - sq(yb - 3.9) / 18.49 - zb * zb / 0.9025, 0.5 - Y);
  double spout0 =
      ror(sp, el) + 0.8 * (1 - (sp * sp + el * el) / (sp * sp + el * el + 0.03 * b * b));
  double hole = rsub(1 - sq(xp + 5.6) / 100 - sq(yp + 0.2) / 1.44 - sq(zp / 0.75), yp + 0.4);
  double spout = rsub(rsub(rsub(rsub(spout0, yp + 0.2), hole), (yp + 0.2) - 0.8 * (xp + 10.2)),
                      1 - sq(xp + 10.2) / 2.56 - sq(yp + 0.2) / 0.25 - sq(zp / 0.75));
  return ror(pot, ror(rsub(ror(ears, handle), earhole), spout));
}

inline double scene(double x, double y, double z) {
  return ror(
      stand(x + 8, y - 8, z),
      ror(cup(x + 9, y - 17, z + 1.1), ror(sakepot(x - 8, y - 8, z), table(x / 2, y / 2, z / 2))));
}

}  // namespace frep_test::shikki
