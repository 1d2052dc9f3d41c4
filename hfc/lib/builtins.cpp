// HyperFun's built-in functions (functions_info[] rows 0-22) as IR: the strict ops carry the
// original's run-time errors (sqrt/log of a negative, tan near a pole, asin/acos range).
// sign() returns 1 for every argument, as the reference does; mod() is fmod of the
// HF_round-ed arguments.
#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

template <Op op>
ValueId unaryFn(Builder& b, std::span<const LibArg> a, LibContext&) {
  return b.unary(op, a[0].value);
}
template <Op op>
ValueId binaryFn(Builder& b, std::span<const LibArg> a, LibContext&) {
  return b.binary(op, a[0].value, a[1].value);
}
ValueId signFn(Builder& b, std::span<const LibArg>, LibContext&) {
  return b.constant(1.0);  // reference defect: if (v<0) r=-1; r=1;
}
ValueId modFn(Builder& b, std::span<const LibArg> a, LibContext&) {
  return b.binary(Op::Fmod, b.unary(Op::Round, a[0].value), b.unary(Op::Round, a[1].value));
}

}  // namespace

void addBuiltins(Table& t) {
  t.push_back({"sqrt", {R}, unaryFn<Op::Sqrt>});
  t.push_back({"exp", {R}, unaryFn<Op::Exp>});
  t.push_back({"log", {R}, unaryFn<Op::Log>});
  t.push_back({"logd", {R}, unaryFn<Op::Log10>});
  t.push_back({"sin", {R}, unaryFn<Op::Sin>});
  t.push_back({"cos", {R}, unaryFn<Op::Cos>});
  t.push_back({"tan", {R}, unaryFn<Op::Tan>});
  t.push_back({"asin", {R}, unaryFn<Op::Asin>});
  t.push_back({"acos", {R}, unaryFn<Op::Acos>});
  t.push_back({"atan", {R}, unaryFn<Op::Atan>});
  t.push_back({"abs", {R}, unaryFn<Op::Abs>});
  t.push_back({"sinh", {R}, unaryFn<Op::Sinh>});
  t.push_back({"cosh", {R}, unaryFn<Op::Cosh>});
  t.push_back({"tanh", {R}, unaryFn<Op::Tanh>});
  t.push_back({"sign", {R}, signFn});
  t.push_back({"mod", {R, R}, modFn});
  t.push_back({"max", {R, R}, binaryFn<Op::Max>});
  t.push_back({"min", {R, R}, binaryFn<Op::Min>});
  t.push_back({"atan2", {R, R}, binaryFn<Op::Atan2>});
  t.push_back({"ceil", {R}, unaryFn<Op::Ceil>});
  t.push_back({"floor", {R}, unaryFn<Op::Floor>});
  t.push_back({"int", {R}, unaryFn<Op::Trunc>});
  t.push_back({"frac", {R}, unaryFn<Op::Frac>});
}

}  // namespace hfc::lib
