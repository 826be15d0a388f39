// tools/meshio/tests/main.cpp — the Catch2 main of rayproof_meshio_tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
