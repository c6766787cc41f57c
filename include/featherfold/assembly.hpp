// featherfold public API: the aircraft -> each analysis's model without a case file (rotor, airframe and
// folding structures, blade strips and modal bases, the feather-stop model from an Aircraft).
#pragma once

#include "assembly/aircraft_models.hpp"       // rotor_model, airframe_model, folding_model
#include "assembly/featherstop_assembly.hpp"  // FeatherStopAssembly, featherstop_inputs, featherstop_model
#include "assembly/rotor_summary.hpp"        // rotor_summary (Lock number, solidity, disc loading, tip speeds)
#include "featherfold/aircraft.hpp"
