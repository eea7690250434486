# Sources of the motion layer (the routine layer's motions: turns, swings, straight drives).
target_sources(tread PRIVATE
  src/tread/motion/motion.cpp
  src/tread/motion/turn.cpp
  src/tread/motion/drive_distance.cpp
  src/tread/motion/follow.cpp
  src/tread/motion/move_to.cpp
  src/tread/motion/follow_path.cpp)
