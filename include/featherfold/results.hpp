// featherfold public API: the result of every analysis, each with one Summary {status, message, counters}.
#pragma once

#include "core/summary.hpp"                   // Status, Summary, Counters
#include "data/airfoil_report.hpp"            // AirfoilReport
#include "data/airframe_modes.hpp"            // AirframeModesResult
#include "data/blade_modes.hpp"               // BladeModesResult
#include "data/featherstop_run.hpp"           // featherstop::FeatherStopResult, Channel, HarmonicAnalysis
#include "data/flutter.hpp"                   // FoldingFlutterResult, FlutterResult, DivergenceResult
#include "data/gust.hpp"                      // FoldingGustResult
#include "data/rotor_summary.hpp"             // rotor::RotorSummary (of featherstop, stability, modes, fan)
#include "data/stability.hpp"                 // stability::StabilityResult
