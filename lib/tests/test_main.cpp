// lib/tests/test_main.cpp — the Catch2 main of rayproof_unit_tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
