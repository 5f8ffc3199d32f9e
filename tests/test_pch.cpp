// The one source of mrsc_test_pch, the target that builds the tests' precompiled header
// (tests/CMakeLists.txt): an executable so that it is compiled with the test programs' -fPIE.
int main() { return 0; }
