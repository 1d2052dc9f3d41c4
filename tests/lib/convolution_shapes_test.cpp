// Convolution triangles and meshes: the closed form equals S^3 times the integral of the
// Cauchy kernel 1/(1 + S^2 r^2)^2 over the triangle (checked by quadrature), the longest-edge
// reordering makes the result independent of vertex order, and a mesh is the sum of its
// triangles.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;

double callTri(const V& tri, const V& S, double T, const V& p) {
  LibCall k;
  k.x().array(tri, "vect").array(S, "S").real(T);
  return valueAt(k.build("hfconvtriangle"), p);
}

// Midpoint quadrature of the kernel over triangle (a, b, c) on an n x n barycentric grid.
double quadrature(const double* a, const double* b, const double* c, double S, const V& p, int n) {
  double e1[3], e2[3], cr[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = b[i] - a[i];
    e2[i] = c[i] - a[i];
  }
  cr[0] = e1[1] * e2[2] - e1[2] * e2[1];
  cr[1] = e1[2] * e2[0] - e1[0] * e2[2];
  cr[2] = e1[0] * e2[1] - e1[1] * e2[0];
  double area = 0.5 * std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
  double sum = 0;
  int cells = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n - i; ++j)
      for (int up = 0; up < 2; ++up) {
        if (up && i + j == n - 1) continue;
        double u = up ? (i + 2.0 / 3) / n : (i + 1.0 / 3) / n;
        double v = up ? (j + 2.0 / 3) / n : (j + 1.0 / 3) / n;
        double q[3], r2 = 0;
        for (int k = 0; k < 3; ++k) {
          q[k] = a[k] + u * e1[k] + v * e2[k];
          r2 += (q[k] - p[k]) * (q[k] - p[k]);
        }
        double den = 1 + S * S * r2;
        sum += 1 / (den * den);
        ++cells;
      }
  return sum * area / cells;
}

TEST(LibConvolutionShapes, TriangleIsTheKernelIntegral) {
  Rng r;
  for (int it = 0; it < 40; ++it) {
    V tri = r.vec(9, -2, 2), p = r.vec(3, -3, 3);
    double S = r.uni(0.5, 1.5);
    double got = callTri(tri, {S}, 0, p);
    // The closed form of hfConvTriangle.c is S^3 times the kernel's integral (the line
    // kernel is the plain integral).
    double want = S * S * S * quadrature(&tri[0], &tri[3], &tri[6], S, p, 300);
    EXPECT_TRUE(near(got, want, 2e-3)) << it;
  }
}

TEST(LibConvolutionShapes, VertexOrderAndMesh) {
  Rng r;
  for (int it = 0; it < 50; ++it) {
    V t = r.vec(9, -2, 2), p = r.vec(3, -3, 3);
    V rot = {t[3], t[4], t[5], t[6], t[7], t[8], t[0], t[1], t[2]};
    EXPECT_TRUE(near(callTri(t, {1.2}, 0.1, p), callTri(rot, {1.2}, 0.1, p), 1e-8));
    // Mesh: 4 vertices, 2 triangles (1-based indices, truncated).
    V verts = r.vec(12, -2, 2);
    V tris = {1.7, 2, 3, 3.2, 4, 1};
    LibCall k;
    k.x().array(verts, "vect").array(tris, "tri").array({0.8, 1.3}, "S").real(0.2);
    double mesh = valueAt(k.build("hfconvmesh"), p);
    V t1(verts.begin(), verts.begin() + 9);
    V t2 = {verts[6],  verts[7], verts[8], verts[9], verts[10],
            verts[11], verts[0], verts[1], verts[2]};
    double want = callTri(t1, {0.8}, 0, p) + callTri(t2, {1.3}, 0, p) - 0.2;
    EXPECT_TRUE(near(mesh, want, 1e-9));
  }
}

}  // namespace
}  // namespace hfc::test
