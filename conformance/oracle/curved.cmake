# The oracle of the curved shapes (issue 4): sources and oracle tests, appended here.
list(APPEND RAYPROOF_ORACLE_CURVED_SOURCES
)
list(APPEND RAYPROOF_ORACLE_CURVED_TESTS
)
