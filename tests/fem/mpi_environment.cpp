// One MPI/PETSc session for the whole test process (MPI cannot be initialised twice).
#include <memory>

#include <gtest/gtest.h>

#include "cellbreak/fem/fem_runs.hpp"

namespace {

class MpiEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { session_ = std::make_unique<cellbreak::fem::MpiSession>(); }
  void TearDown() override { session_.reset(); }

 private:
  std::unique_ptr<cellbreak::fem::MpiSession> session_;
};

[[maybe_unused]] ::testing::Environment* const kMpi =
    ::testing::AddGlobalTestEnvironment(new MpiEnvironment);

}  // namespace
