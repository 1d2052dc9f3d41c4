// The rendering backends the known-answer suites run on, each behind frep::Renderer: a test
// written once over BackendTest (or BackendCaseTest, for a list of cases) runs on every backend
// (test names .../cpu, .../gpu, .../cpu_<case>). A new backend gets every suite by adding its
// factory to allBackends() (backend.cpp).
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "hfc/ir/ir.h"
#include "render/renderer.h"

namespace frep::test {

struct Backend {
  std::string name;  // "cpu", "gpu": the test-name suffix
  // Empty when the backend can render here, else why not (no GL context, say).
  std::function<std::string()> unavailable;
  // A renderer of the program; modelFile names the model in diagnostics.
  std::function<std::unique_ptr<Renderer>(const hfc::Program&, const std::string& modelFile)> make;
};

// gtest prints a parameter with this: the backend's name.
inline void PrintTo(const Backend& b, std::ostream* os) { *os << b.name; }

const std::vector<Backend>& allBackends();
// The backend of that name; throws std::out_of_range on an unknown one.
const Backend& backendNamed(const std::string& name);

// Skips the running test (with the reason) where the backend cannot render here, which for
// the GPU is only when no GL context can be made. For SetUp.
void skipUnlessAvailable(const Backend& b);

// What the fixtures share: renderers of the test's backend.
class BackendUser {
 public:
  virtual ~BackendUser() = default;

 protected:
  virtual const Backend& backend() const = 0;
  std::unique_ptr<Renderer> renderer(const hfc::Program& program,
                                     const std::string& modelFile = "test.hf") const {
    return backend().make(program, modelFile);
  }
  // One render of s with a new renderer; *info (when given) gets its RenderInfo.
  Frame render(const hfc::Program& program, const Scene& s, RenderInfo* info = nullptr,
               const std::string& modelFile = "test.hf") const {
    RenderInfo local;
    return renderer(program, modelFile)->render(s, info ? *info : local);
  }
};

// A suite run once per backend.
class BackendTest : public testing::TestWithParam<Backend>, public BackendUser {
 protected:
  void SetUp() override { skipUnlessAvailable(GetParam()); }
  const Backend& backend() const override { return GetParam(); }
};

// A suite run per backend and case.
template <class Case>
class BackendCaseTest : public testing::TestWithParam<std::tuple<Backend, Case>>,
                        public BackendUser {
 protected:
  void SetUp() override { skipUnlessAvailable(backend()); }
  const Backend& backend() const override { return std::get<0>(this->GetParam()); }
  const Case& testCase() const { return std::get<1>(this->GetParam()); }
};

inline std::string backendTestName(const testing::TestParamInfo<Backend>& info) {
  return info.param.name;
}

}  // namespace frep::test

// Runs the suite on every backend: Backends/<Suite>.<Test>/<backend>.
#define FREP_INSTANTIATE_FOR_BACKENDS(Suite)                                              \
  INSTANTIATE_TEST_SUITE_P(Backends, Suite, testing::ValuesIn(frep::test::allBackends()), \
                           frep::test::backendTestName)

// Runs the suite on every backend and case (cases: a generator such as testing::Values(...),
// caseName: std::string(const Case&)): Backends/<Suite>.<Test>/<backend>_<case>.
#define FREP_INSTANTIATE_FOR_BACKENDS_AND_CASES(Suite, cases, caseName)                       \
  INSTANTIATE_TEST_SUITE_P(                                                                   \
      Backends, Suite, testing::Combine(testing::ValuesIn(frep::test::allBackends()), cases), \
      [](const auto& info) {                                                                  \
        return std::get<0>(info.param).name + "_" + caseName(std::get<1>(info.param));        \
      })
