# Behaviour guard: every shipped experiment, both plants, fixed seeds; each
# dataset's SHA-256 must equal data/regression/baseline.txt (see
# scripts/regression-check). About 2 min of CPU; labelled integration so the
# ASan run (where it would take 20 times longer and check the same bits) skips it.
add_test(NAME regression_bitwise_datasets
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/regression-check
                 --slung $<TARGET_FILE:slung>)
set_tests_properties(regression_bitwise_datasets PROPERTIES LABELS integration TIMEOUT 900
                     SKIP_RETURN_CODE 77)

# Size rules: no source file over 400 lines, no function over 80 (scripts/check-sizes).
add_test(NAME source_sizes_within_limits
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-sizes)

# Every equation docs/equations.md lists is cited in the code (scripts/check-equations).
add_test(NAME equations_cited_in_code
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-equations)
