// Reading parameter structs from YAML with errors that name the file and the key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// Thrown for any bad configuration; what() names the file and the key.
class ConfigError : public std::runtime_error
{
 public:
  using std::runtime_error::runtime_error;
};

/**
 * A view on one YAML mapping of a parameter file.
 *
 * Typical use in a loader:
 * @code
 *   YamlParams p = YamlParams::loadFile(path);
 *   p.get("cell_size_m", params.cell_size_m);      // optional, keeps the default
 *   p.require("sensor_model_file", params.file);    // mandatory
 *   p.finish();                                     // unknown keys are errors (typos)
 * @endcode
 * Every error is a ConfigError with the message "<file>: key '<path>': <reason>".
 */
class YamlParams
{
 public:
  /// Parses @p path; throws ConfigError naming the file when it is missing or not YAML.
  static YamlParams loadFile(const std::string& path);
  /// Wraps an already parsed node; @p file is used only in error messages.
  YamlParams(YAML::Node node, std::string file, std::string key_prefix = "");

  /// Reads @p key into @p value if present; a present key of the wrong type is an error.
  template <class T>
  bool get(const std::string& key, T& value) const;
  /// Like get() but a missing key is an error.
  template <class T>
  void require(const std::string& key, T& value) const;

  bool has(const std::string& key) const;
  /// The sub-mapping at @p key (must exist and be a mapping).
  YamlParams child(const std::string& key) const;
  /// The elements of the sequence at @p key (must exist and be a sequence of mappings).
  std::vector<YamlParams> childList(const std::string& key) const;
  /// Reads a sequence of numbers at @p key (must exist).
  std::vector<double> requireNumbers(const std::string& key) const;

  /// Fails for every key of this mapping that no get/require/child call asked for.
  void finish() const;

  /// Throws ConfigError "<file>: key '<prefix><key>': <reason>".
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

  const std::string& file() const { return file_; }
  /// Directory of the file, for resolving relative paths inside it ("" if none).
  std::string directory() const;
  /// @p path unchanged when absolute, otherwise relative to directory().
  std::string resolvePath(const std::string& path) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::shared_ptr<std::set<std::string>> used_;
};

/// Runs @p params.validate() and reports its complaint (a ConfigError) against @p file.
template <class Params>
void validateIn(const Params& params, const std::string& file)
{
  try {
    params.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(file + ": " + e.what());
  }
}

template <class T>
bool YamlParams::get(const std::string& key, T& value) const
{
  used_->insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) return false;
  try {
    value = n.as<T>();
  } catch (const YAML::Exception&) {
    fail(key, "cannot be read as the expected type (value '" + YAML::Dump(n) + "')");
  }
  return true;
}

template <class T>
void YamlParams::require(const std::string& key, T& value) const
{
  if (!get(key, value)) fail(key, "is missing");
}

}  // namespace rfid_stereo_nav::core
