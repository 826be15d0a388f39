// tools/embree/tests/main.cpp — Catch2's main for the Embree adapter tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
