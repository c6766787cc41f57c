// featherfold public API: case files opened with their aircraft file and key-path overrides set from outside
// (as studies and the Python package set them), the resolved aircraft, and the result tables as written.
#pragma once

#include "core/case_include.hpp"  // PathOverride, ScopedCaseOverrides
#include "core/diagnostics.hpp"   // InputError, InputIssue, SolverError, InternalError
#include "core/input.hpp"         // open_case_file, CaseFile
#include "core/output.hpp"        // ScopedOutputCapture, CapturedOutput, CapturedTable, OutputError
#include "io/case_show.hpp"       // io::resolved_aircraft, io::shown_text
