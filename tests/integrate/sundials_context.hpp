#pragma once
// A SUNDIALS context for the tests of the compiled operations (freed at scope end).
#include <sundials/sundials_context.h>

namespace scole::integrate::testing {

class Context {
 public:
  Context() { SUNContext_Create(nullptr, &ctx_); }
  ~Context() { SUNContext_Free(&ctx_); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  operator SUNContext() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

}  // namespace scole::integrate::testing
