#include "stability_config.h"

namespace slung::experiments {

StabilityConfig ParseStability(const toml::table& table, std::vector<std::string>* problems) {
  return schema::ReadConfig<StabilityConfig>(ConfigReader(table, "", problems).Table("stability"));
}

}  // namespace slung::experiments
