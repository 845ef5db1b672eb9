#pragma once
// Shared by the libFuzzer harnesses (docs/fuzzing.md). core::InputError is the expected
// outcome of bad input; every other exception is a finding: it is printed with its type
// and the process aborts, so libFuzzer saves the input as a crash artifact.
#include <cxxabi.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <typeinfo>

namespace hydromech::fuzz {

[[noreturn]] inline void Finding(const char* harness, const std::exception& e) {
  int status = 0;
  char* type = abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status);
  std::fprintf(stderr, "%s: unexpected exception %s: %s\n", harness, status == 0 ? type : typeid(e).name(), e.what());
  std::abort();
}

[[noreturn]] inline void Finding(const char* harness, const char* what) {
  std::fprintf(stderr, "%s: %s\n", harness, what);
  std::abort();
}

}  // namespace hydromech::fuzz
