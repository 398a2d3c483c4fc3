// fit_sensor_model: fits the table sensor model (detection frequency per antenna-frame cell,
// the paper's Fig. 5) from a calibration recording of tags at known positions.
//
//   fit_sensor_model --csv calibration.csv --tag calibration:0:0 --out model.yaml
//                    [--cell-size-m 0.1] [--extent-m XMIN,XMAX,YMIN,YMAX] [--smoothing-cells 1]

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/rfid/cycle_csv.h"
#include "rfid_stereo_nav/core/rfid/sensor_model_fit.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "fit_sensor_model: " << why
            << "\nusage: fit_sensor_model --csv FILE --tag ID:X:Y [--tag ...] --out FILE.yaml"
               " [--cell-size-m C] [--extent-m XMIN,XMAX,YMIN,YMAX] [--smoothing-cells S]\n";
  std::exit(2);
}

struct Options
{
  std::string csv_path, out_path;
  /// The calibration tags: id -> position in the map (x, y) [m].
  std::map<std::string, std::pair<double, double>> tags;
  TableFitParams params;
};

/// The flags in order; throws std::invalid_argument for a number that does not parse.
Options parseFlags(int argc, char** argv)
{
  Options o;
  TableFitParams& params = o.params;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--csv") {
      o.csv_path = v;
    } else if (a == "--out") {
      o.out_path = v;
    } else if (a == "--tag") {
      const auto c1 = v.find(':'), c2 = v.rfind(':');
      if (c1 == std::string::npos || c1 == c2) usage("--tag takes ID:X:Y");
      o.tags[v.substr(0, c1)] = {std::stod(v.substr(c1 + 1, c2 - c1 - 1)),
                                 std::stod(v.substr(c2 + 1))};
    } else if (a == "--cell-size-m") {
      params.cell_size_m = std::stod(v);
    } else if (a == "--smoothing-cells") {
      params.smoothing_sigma_cells = std::stod(v);
    } else if (a == "--extent-m") {
      std::stringstream ss(v);
      char comma;
      ss >> params.x_min_m >> comma >> params.x_max_m >> comma >> params.y_min_m >> comma >>
          params.y_max_m;
      if (!ss) usage("--extent-m takes XMIN,XMAX,YMIN,YMAX");
    } else {
      usage("unknown argument " + a);
    }
  }
  return o;
}

/// The options of the command line; a bad argument exits through usage().
Options parseArgs(int argc, char** argv)
{
  Options o;
  try {
    o = parseFlags(argc, argv);
  } catch (const std::invalid_argument&) {
    usage("a number could not be read");
  }
  if (o.csv_path.empty() || o.out_path.empty() || o.tags.empty())
    usage("--csv, --tag and --out are required");
  return o;
}

struct Result
{
  SensorTable table;
  std::size_t samples = 0;  ///< (cycle, tag) pairs the table was fitted from
};

/// Reads the recording and fits the table. A CSV that cannot be opened exits through
/// usage(); one that does not parse, or a fit that fails, throws.
Result run(const Options& o)
{
  std::ifstream in(o.csv_path);
  if (!in) usage("cannot open " + o.csv_path);
  const std::vector<InventoryCycle> cycles = readCyclesCsv(in, o.csv_path);
  TableModelFitter fitter(o.params);
  for (const InventoryCycle& c : cycles) {
    for (const auto& [id, xy] : o.tags) {
      bool seen = false;
      for (const TagRead& r : c.reads) seen = seen || r.tag_id == id;
      fitter.add(c.antennas.front().pose_in_map, xy.first, xy.second, seen);
    }
  }
  return Result{fitter.fit(), fitter.samples()};
}

/// Writes the table to --out and prints the summary line; throws when it cannot be written.
void report(const Result& r, const Options& o)
{
  writeTableSensorModel(
      r.table, o.out_path,
      "fitted from " + o.csv_path + ", " + std::to_string(r.samples) + " samples");
  std::printf("%zu samples, %d x %d cells, p_outside %.3f -> %s\n", r.samples, r.table.size_x,
              r.table.size_y, r.table.p_outside, o.out_path.c_str());
}

}  // namespace

int main(int argc, char** argv)
{
  const Options options = parseArgs(argc, argv);
  try {
    report(run(options), options);
  } catch (const std::exception& e) {
    std::cerr << "fit_sensor_model: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
