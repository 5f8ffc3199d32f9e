// The Catch2 main, alone in its file (one object for every test executable).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
