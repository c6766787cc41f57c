// featherfold public API: the aircraft and its parts as plain data (SI), and the airfoil tables they use.
#pragma once

#include "aero/airfoil_set.hpp"                  // AirfoilSet, bundled tables
#include "aero/airfoil_table.hpp"                // AirfoilTable
#include "airframe/airframe_model.hpp"           // airframe::AirframeModel (wing, pylon, hub)
#include "core/units.hpp"                        // UnitSystem, dimensions, constants
#include "data/featherstop_model.hpp"            // featherstop::FeatherStopModel
#include "data/folding_model.hpp"                // FoldingModel (wing, pylon, folding blades)
#include "rotor/rotor_model.hpp"                 // rotor::RotorModel (rotor, hub, blade table)
#include "structure/blade_structure.hpp"         // structure::BladeStructure, BladeSectionTable
