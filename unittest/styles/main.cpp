// main() of test_mps_styles: MPI around GoogleTest. Every rank runs every test (LAMMPS
// instances live on MPI_COMM_WORLD); rank 0 prints the usual report, the other ranks print only
// their own failed assertions, and the exit status is the same on all ranks.

#include "gmock/gmock.h"
#include "gtest/gtest.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <mpi.h>

namespace {

class RankFailurePrinter : public ::testing::EmptyTestEventListener {
 public:
  explicit RankFailurePrinter(int rank) : rank(rank) {}
  // (UnitTest::current_test_info() would deadlock in OnTestPartResult: keep the name here.)
  void OnTestStart(const ::testing::TestInfo &info) override
  {
    test = std::string(info.test_suite_name()) + "." + info.name();
  }
  void OnTestPartResult(const ::testing::TestPartResult &r) override
  {
    if (!r.failed()) return;
    fprintf(stderr, "[rank %d] %s: %s:%d: %s\n", rank, test.c_str(),
            r.file_name() ? r.file_name() : "?", r.line_number(), r.message());
  }

 private:
  int rank;
  std::string test;
};

} // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  // only the test that asks for it auto-loads plugins
  unsetenv("LAMMPS_PLUGIN_PATH");
  ::testing::InitGoogleMock(&argc, argv);

  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new RankFailurePrinter(me));
  }

  const int rc = RUN_ALL_TESTS();
  int all = 0;
  MPI_Allreduce(&rc, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return all;
}
