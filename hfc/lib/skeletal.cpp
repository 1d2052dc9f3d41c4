// hfLib skeletal implicit primitives (hflib.md §1): Blinn's blobby, Nishimura's metaball
// (strict r < d for the outer piece, as the C code has) and Wyvill's soft object. N is the
// size of the x0 array; the other arrays are read with the same index (a compile error if
// one of them is shorter).
#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

// |p - (x0_i, y0_i, z0_i)|^2
ValueId dist2(Call& k, Builder& b, int i) {
  ValueId p[3];
  k.point(0, p);
  ValueId d0 = b.sub(p[0], k.elem(1, i)), d1 = b.sub(p[1], k.elem(2, i)),
          d2 = b.sub(p[2], k.elem(3, i));
  return sumSq3(b, d0, d1, d2);
}

HF_LIB_FN(blobby, "hfBlobby") {
  if (!k.x3()) return k.sentinel();
  int n = k.size(1);
  ValueId sum = b.constant(0.0);
  for (int i = 0; i < n; ++i) {
    ValueId r2 = dist2(k, b, i);
    ValueId term = b.mul(k.elem(5, i), b.unary(Op::Exp, b.mul(b.neg(k.elem(4, i)), r2)));
    sum = b.add(sum, term);
  }
  return b.sub(sum, k.real(6));
}

HF_LIB_FN(metaball, "hfMetaball") {
  if (!k.x3()) return k.sentinel();
  int n = k.size(1);
  ValueId mb = b.constant(0.0);
  for (int i = 0; i < n; ++i) {
    ValueId bi = k.elem(4, i), di = k.elem(5, i);
    ValueId active = gt(b, di, b.constant(0.0));
    ValueId r = b.unary(Op::Sqrt, dist2(k, b, i));
    ValueId rd = b.div(r, guardDen(b, active, di));
    ValueId inner =
        b.add(mb, b.mul(bi, b.sub(b.constant(1.0), b.mul(b.mul(b.constant(3.0), rd), rd))));
    ValueId om = b.sub(b.constant(1.0), rd);
    ValueId outer = b.add(mb, b.mul(b.mul(b.mul(b.constant(1.5), bi), om), om));
    ValueId piece =
        b.select(le(b, r, b.div(di, b.constant(3.0))), inner, b.select(lt(b, r, di), outer, mb));
    mb = b.select(active, piece, mb);
  }
  return b.sub(mb, k.real(6));
}

HF_LIB_FN(soft, "hfSoft") {
  if (!k.x3()) return k.sentinel();
  int n = k.size(1);
  ValueId s = b.constant(0.0);
  for (int i = 0; i < n; ++i) {
    ValueId di = k.elem(4, i);
    ValueId r2 = dist2(k, b, i);
    ValueId r4 = b.mul(r2, r2);
    ValueId inside = le(b, b.unary(Op::Sqrt, r2), di);
    ValueId dg = guardDen(b, inside, di);
    ValueId d2 = b.mul(dg, dg), d4 = b.mul(d2, d2);
    ValueId t = b.sub(b.add(s, b.constant(1.0)),
                      b.div(b.mul(b.constant(22.0), r2), b.mul(b.constant(9.0), d2)));
    t = b.add(t, b.div(b.mul(b.constant(17.0), r4), b.mul(b.constant(9.0), d4)));
    t = b.sub(t,
              b.div(b.mul(b.mul(b.constant(4.0), r4), r2), b.mul(b.mul(b.constant(9.0), d4), d2)));
    s = b.select(inside, t, s);
  }
  return b.sub(s, k.real(5));
}

}  // namespace

void addSkeletal(Table& t) {
  t.push_back({"hfblobby", {A, A, A, A, A, A, R}, blobby});
  t.push_back({"hfmetaball", {A, A, A, A, A, A, R}, metaball});
  t.push_back({"hfsoft", {A, A, A, A, A, R}, soft});
}

}  // namespace hfc::lib
