# Found by fuzz_case_yaml: an alias inside its own anchor makes a cyclic document; walking it overflowed the
# stack (core/input.cpp check_document, before any reader). Now: at most 64 levels, file:line error.
units: in-lbf-s
a0: &a0 [1, *a0]
airframe: *a0
