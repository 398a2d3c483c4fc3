#include "rfid_stereo_nav/core/rfid/sensor_model.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/rfid/simplified_sensor_model.h"
#include "rfid_stereo_nav/core/rfid/table_sensor_model.h"

namespace rfid_stereo_nav::core
{

SensorModelPtr loadSensorModel(const std::string& path)
{
  return loadSensorModel(YamlParams::loadFile(path));
}

SensorModelPtr loadSensorModel(const YamlParams& params)
{
  std::string type;
  params.require("type", type);
  SensorModelPtr model;
  if (type == "simplified") {
    model = std::make_shared<SimplifiedSensorModel>(SimplifiedSensorModel::paramsFromYaml(params));
  } else if (type == "table") {
    model = std::make_shared<TableSensorModel>(TableSensorModel::tableFromYaml(params));
  } else {
    params.fail("type", "must be 'simplified' or 'table', not '" + type + "'");
  }
  std::string description;  // free text for the reader of the file
  params.get("description", description);
  params.finish();
  return model;
}

}  // namespace rfid_stereo_nav::core
