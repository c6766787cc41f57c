// featherfold public API: case files (YAML) into models and options, and results into CSV (units in the
// headers) and JSON summaries. Readers only read; writers only write.
#pragma once

#include "io/airfoil_input.hpp"
#include "io/airfoil_output.hpp"
#include "io/airframe_input.hpp"
#include "io/airframe_output.hpp"
#include "io/blade_input.hpp"
#include "io/featherstop_input.hpp"
#include "io/featherstop_output.hpp"
#include "io/flutter_input.hpp"
#include "io/flutter_output.hpp"
#include "io/folding_input.hpp"
#include "io/gust_input.hpp"
#include "io/gust_output.hpp"
#include "io/modes_output.hpp"
#include "io/stability_input.hpp"
#include "io/stability_output.hpp"
