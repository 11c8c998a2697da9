#pragma once
// Exceptions thrown inside an OpenMP loop, held until the loop is over (an
// exception must not leave a parallel region): the one of the lowest loop
// index is rethrown, so the message is the same on any number of threads.
#include <cstddef>
#include <exception>

namespace clogsim {

class ParallelErrors {
 public:
  /// Runs f() for loop index `index`, keeping what it throws.
  template <class F>
  void run(std::ptrdiff_t index, F&& f) {
    try {
      f();
    } catch (...) {
      keep(index, std::current_exception());
    }
  }
  /// After the loop: rethrows the kept exception of the lowest index, if any.
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void keep(std::ptrdiff_t index, std::exception_ptr e) {
#pragma omp critical(clogsim_parallel_errors)
    if (!error_ || index < index_) {
      index_ = index;
      error_ = std::move(e);
    }
  }
  std::ptrdiff_t index_ = 0;
  std::exception_ptr error_;
};

}  // namespace clogsim
