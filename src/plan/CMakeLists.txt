# Sources of the plan module.
target_sources(hump_core PRIVATE collision_set.cpp)
target_sources(hump_core PRIVATE phase_check.cpp)
target_sources(hump_core PRIVATE hand_posture.cpp target_posture.cpp)
target_sources(hump_core PRIVATE bounce_posture.cpp bounce_solve.cpp)
target_sources(hump_core PRIVATE planner.cpp plan_task.cpp target_choice.cpp target_seeds.cpp nlp_memo.cpp)
target_sources(hump_core PRIVATE guide_path.cpp via_movement.cpp)
target_sources(hump_core PRIVATE settings.cpp plan_deadline.cpp)
# The strategy name of a planned movement and the names of its failure, for the planner and
# the result reader.
target_sources(hump_core PRIVATE movement_strategy.cpp plan_result.cpp)
target_sources(hump_core PRIVATE batch.cpp)
