// The one header of mrsc as a library: #include <mrsc/mrsc.hpp>, link mrsc::api (docs/library.md).
// Load a model, then check, analyze, simulate, crosscheck, export, sweep or synthesize as the command of that name does.
#pragma once

#include "mrsc/api/Facade.hpp"
#include "mrsc/api/Crosscheck.hpp"
#include "mrsc/api/Export.hpp"
#include "mrsc/api/Sweep.hpp"
#include "mrsc/api/SweepShare.hpp"
#include "mrsc/api/Synthesize.hpp"
