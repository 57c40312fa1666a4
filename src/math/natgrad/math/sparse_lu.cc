#include "natgrad/math/sparse_lu.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include <SuiteSparse_config.h>
#include <umfpack.h>

namespace natgrad {
namespace {

static_assert(std::is_same_v<SuiteSparse_long, std::int64_t>,
              "SparseLu's indices are UMFPACK's 64-bit SuiteSparse_long");

// UMFPACK's factorisation of a 10⁶-state gridworld touches about 1.5 GB of fresh memory, and on
// this machine's 4 KiB pages the page faults took half of its time. Blocks of 32 MiB and more
// are therefore advised to be backed by transparent huge pages (2 MiB) where the kernel allows
// it ("madvise" mode, the default); measured in docs/benchmarks.md. Nothing else changes: the
// block is still malloc's, freed by free.
void* AdviseHugePages(void* block, std::size_t bytes) {
  constexpr std::size_t kLarge = std::size_t{32} << 20, kHugePage = std::size_t{2} << 20;
  if (block != nullptr && bytes >= kLarge) {
    const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(block);
    const std::uintptr_t first = (start + kHugePage - 1) / kHugePage * kHugePage;
    const std::uintptr_t last = (start + bytes) / kHugePage * kHugePage;
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
  return block;
}

void* MallocHuge(std::size_t bytes) { return AdviseHugePages(std::malloc(bytes), bytes); }
void* CallocHuge(std::size_t count, std::size_t size) {
  return AdviseHugePages(std::calloc(count, size), count * size);
}
void* ReallocHuge(void* block, std::size_t bytes) {
  return AdviseHugePages(std::realloc(block, bytes), bytes);
}

// SuiteSparse's allocator is a process-wide table meant to be set before any thread starts, so
// it is set during static initialisation, before main.
const bool kHugePageAllocatorInstalled = [] {
  SuiteSparse_config.malloc_func = MallocHuge;
  SuiteSparse_config.calloc_func = CallocHuge;
  SuiteSparse_config.realloc_func = ReallocHuge;
  return true;
}();

[[noreturn]] void Fail(const std::string& what, const char* step, int status) {
  if (status == UMFPACK_ERROR_out_of_memory) throw std::bad_alloc();
  throw std::invalid_argument(
      "sparse LU of " + what + ": UMFPACK " + step + " failed with status " +
      std::to_string(status) +
      (status == UMFPACK_WARNING_singular_matrix ? " (the matrix is singular)" : ""));
}

}  // namespace

void SparseLu::NumericDeleter::operator()(void* numeric) const {
  umfpack_dl_free_numeric(&numeric);
}

SparseLu::SparseLu(Eigen::SparseMatrix<double> M, std::string what) : what_(std::move(what)) {
  if (M.rows() != M.cols()) {
    throw std::invalid_argument("sparse LU of " + what_ + ": the matrix is " +
                                std::to_string(M.rows()) + "x" + std::to_string(M.cols()) +
                                ", not square");
  }
  M_ = M;  // M's indices widened to 64 bits
  M_.makeCompressed();
  const auto n = static_cast<SuiteSparse_long>(M_.rows());
  void* symbolic = nullptr;
  auto status = umfpack_dl_symbolic(n, n, M_.outerIndexPtr(), M_.innerIndexPtr(), M_.valuePtr(),
                                    &symbolic, nullptr, nullptr);
  if (status != UMFPACK_OK) Fail(what_, "symbolic analysis", static_cast<int>(status));
  void* numeric = nullptr;
  status = umfpack_dl_numeric(M_.outerIndexPtr(), M_.innerIndexPtr(), M_.valuePtr(), symbolic,
                              &numeric, nullptr, nullptr);
  umfpack_dl_free_symbolic(&symbolic);
  numeric_.reset(numeric);
  if (status != UMFPACK_OK) Fail(what_, "factorisation", static_cast<int>(status));
}

Eigen::VectorXd SparseLu::SolveSystem(int system, const Eigen::VectorXd& b) const {
  if (b.size() != M_.rows()) {
    throw std::invalid_argument("sparse LU of " + what_ + ": the right-hand side has " +
                                std::to_string(b.size()) + " entries, the matrix " +
                                std::to_string(M_.rows()) + " rows");
  }
  Eigen::VectorXd x(b.size());
  const auto status =
      umfpack_dl_solve(system, M_.outerIndexPtr(), M_.innerIndexPtr(), M_.valuePtr(), x.data(),
                       b.data(), numeric_.get(), nullptr, nullptr);
  if (status != UMFPACK_OK) Fail(what_, "solve", static_cast<int>(status));
  return x;
}

Eigen::VectorXd SparseLu::Solve(const Eigen::VectorXd& b) const {
  return SolveSystem(UMFPACK_A, b);
}

Eigen::VectorXd SparseLu::SolveTransposed(const Eigen::VectorXd& b) const {
  return SolveSystem(UMFPACK_At, b);
}

std::unique_ptr<SparseSystem> FactoriseByUmfpack(Eigen::SparseMatrix<double> M, std::string what) {
  return std::make_unique<SparseLu>(std::move(M), std::move(what));
}

}  // namespace natgrad
