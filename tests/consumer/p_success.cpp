// The consumer project's one program: P(success) of a model file, from the installed mrsc library.
// It prints the double with 17 significant digits, so run-consumer.sh can compare it with the command's.
#include <mrsc/mrsc.hpp>  // the facade, as a user's program includes it

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: p_success MODEL.yaml\n");
    return 2;
  }
  try {
    const mrsc::AnalyzeReport report = mrsc::analyze(mrsc::load_model(argv[1]));
    std::printf("%.17g\n", report.result.p_success.value);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "p_success: %s\n", e.what());
    return 2;
  }
  return 0;
}
