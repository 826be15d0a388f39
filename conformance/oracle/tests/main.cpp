// conformance/oracle/tests/main.cpp — Catch2 v2 main for the oracle's tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
