// The one Catch2 main shared by every test binary. A test case that asserts
// nothing fails (Catch2's warning NoAssertions is always on): a test must
// check something that a regression would break. Catch2 v2 takes one -w
// option only, so the CTest registrations pass -w NoTests (a test name that
// matches no test fails) and this main adds NoAssertions.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

int main(int argc, char* argv[]) {
  Catch::Session session;
  if (const int status = session.applyCommandLine(argc, argv); status != 0) return status;
  session.configData().warnings =
      static_cast<Catch::WarnAbout::What>(session.configData().warnings | Catch::WarnAbout::NoAssertions);
  return session.run();
}
