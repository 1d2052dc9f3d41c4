// The batch evaluator's first calls from many threads at once: each chunk size's dispatch
// table is filled on first use, so threads released together by a barrier all make that
// first call at the same moment; every one of them must still compute the same values as
// the point evaluator. A race there shows only now and then, so the scene is played in 60
// fresh processes (fork before any batch evaluation: each child starts with unfilled tables).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <barrier>
#include <thread>

#include "tests/batch/batch_test_util.h"

namespace hfc::test {
namespace {

// A little of everything the dispatch table routes: arithmetic, a branch, a loop.
Program mixed() {
  Program p;
  Builder b(p);
  int s = b.newSlot("s"), i = b.newSlot("i");
  ValueId x = b.input(0), y = b.input(1), z = b.input(2);
  b.store(s, b.sub(b.constant(4), b.add(b.sq(x), b.add(b.sq(y), b.sq(z)))));
  b.store(i, b.constant(0));
  b.beginLoop(0);
  b.loopTest(b.binary(Op::Lt, b.load(i), b.unary(Op::Abs, x)));
  b.store(s, b.add(b.load(s), b.unary(Op::Sin, y)));
  b.store(i, b.add(b.load(i), b.constant(1)));
  b.endLoop();
  b.beginIf(b.binary(Op::Gt, z, b.constant(0)));
  b.store(s, b.mul(b.load(s), b.constant(2)));
  b.endIf();
  p.result = b.load(s);
  return p;
}

TEST(BatchThreads, SimultaneousFirstCallsAgreeWithThePointEvaluator) {
  const Program p = mixed();
  const PointEvaluator point(p);
  constexpr int kThreads = 16;
  const int sizes[] = {16, 64, 128, 256, 512, 1000};  // every chunk size's first call
  Points pts = randomPoints(1000, 3.f, 5);
  std::vector<double> want(pts.n());
  for (int i = 0; i < pts.n(); ++i) {
    const double xd[3] = {pts.x[i], pts.y[i], pts.z[i]};
    want[i] = point.eval(xd, {}).value;
  }
  auto scene = [&] {  // in a child: 0 when every thread computed every value right
    std::barrier start(kThreads);
    std::atomic<int> wrong{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&] {
        BatchEvaluator batch(p);
        std::vector<float> f(pts.n());
        for (int n : sizes) {
          start.arrive_and_wait();
          batch.eval(pts.x.data(), pts.y.data(), pts.z.data(), f.data(), n);
          for (int i = 0; i < n; ++i)
            if (!(std::fabs(f[i] - want[i]) <= 1e-4 * (1 + std::fabs(want[i])))) ++wrong;
        }
      });
    for (auto& th : threads) th.join();
    return wrong.load() == 0 ? 0 : 1;
  };
  int failed = 0, crashed = 0;
  for (int run = 0; run < 60; ++run) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0) << "fork failed";
    if (pid == 0) _exit(scene());
    int status = 0;
    pid_t got = 0;
    for (int waited = 0; (got = waitpid(pid, &status, WNOHANG)) == 0 && waited < 3000; ++waited)
      usleep(10000);
    if (got == 0) {  // 30 s: stuck (a broken dispatch table can loop forever)
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      ++failed;
      continue;
    }
    ASSERT_EQ(got, pid);
    if (WIFSIGNALED(status))
      ++crashed;
    else if (WEXITSTATUS(status) != 0)
      ++failed;
  }
  EXPECT_EQ(crashed, 0) << "processes killed by a signal";
  EXPECT_EQ(failed, 0) << "processes with wrong values";
}

}  // namespace
}  // namespace hfc::test
