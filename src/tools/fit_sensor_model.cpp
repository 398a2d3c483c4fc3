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
#include <string>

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

}  // namespace

int main(int argc, char** argv)
{
  std::string csv, out_path;
  std::map<std::string, std::pair<double, double>> tags;
  TableFitParams params;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (i + 1 >= argc) usage(a + " needs a value");
      const std::string v = argv[++i];
      if (a == "--csv") {
        csv = v;
      } else if (a == "--out") {
        out_path = v;
      } else if (a == "--tag") {
        const auto c1 = v.find(':'), c2 = v.rfind(':');
        if (c1 == std::string::npos || c1 == c2) usage("--tag takes ID:X:Y");
        tags[v.substr(0, c1)] = {std::stod(v.substr(c1 + 1, c2 - c1 - 1)),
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
  } catch (const std::invalid_argument&) {
    usage("a number could not be read");
  }
  if (csv.empty() || out_path.empty() || tags.empty()) usage("--csv, --tag and --out are required");
  try {
    std::ifstream in(csv);
    if (!in) usage("cannot open " + csv);
    const std::vector<InventoryCycle> cycles = readCyclesCsv(in, csv);
    TableModelFitter fitter(params);
    for (const InventoryCycle& c : cycles) {
      for (const auto& [id, xy] : tags) {
        bool seen = false;
        for (const TagRead& r : c.reads) seen = seen || r.tag_id == id;
        fitter.add(c.antennas.front().pose_in_map, xy.first, xy.second, seen);
      }
    }
    const SensorTable table = fitter.fit();
    writeTableSensorModel(
        table, out_path,
        "fitted from " + csv + ", " + std::to_string(fitter.samples()) + " samples");
    std::printf("%zu samples, %d x %d cells, p_outside %.3f -> %s\n", fitter.samples(),
                table.size_x, table.size_y, table.p_outside, out_path.c_str());
  } catch (const std::exception& e) {
    std::cerr << "fit_sensor_model: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
