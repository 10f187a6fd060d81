# Charging knows nothing of geometry: it takes leg lengths and the range.
add_library(hp_charging
  src/charge_profile.cpp
  src/soc_policy.cpp
  src/strategy.cpp
  src/strategy_comparison.cpp
  src/timeline.cpp
)
target_include_directories(hp_charging PUBLIC include)
