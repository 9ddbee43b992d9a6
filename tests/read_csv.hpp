// Reading back the numeric CSV files a run writes (diagnostics.csv, front.csv, ...): io's reader.
#pragma once

#include "io/csv_reader.hpp"

namespace sph::test {

using io::readCsv;

} // namespace sph::test
