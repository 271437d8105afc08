// main() of the test binaries that render: gtest with the logged-error check around every
// test (LoggedErrorCheck.h), so no test passes while the engine logs a GL or validation error.
#include <gtest/gtest.h>

#include "LoggedErrorCheck.h"

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    // gtest owns and deletes its listeners. Appended after the printer, so its OnTestEnd
    // (called in reverse order) reports before the printer writes the test's verdict.
    ::testing::UnitTest::GetInstance()->listeners().Append(new rtgi::test::LoggedErrorListener);
    return RUN_ALL_TESTS();
}
