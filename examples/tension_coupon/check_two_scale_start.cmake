# The two-scale coupon on every push: PYTHON's make_coupon.py writes the decks that are committed
# (single_scale.k and, with --two-scale, two_scale.k), and TWOSCALE runs two_scale.k for END_TIME
# into OUT: it ends normally with the meso model's two cut ends coupled to the shells' edges,
# 2 x 17 x 9 = 306 points found by the automatic search.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/GeneratedIsCurrent.cmake)
file(MAKE_DIRECTORY ${OUT})
require_generated(${PYTHON} ${SOURCE}/make_coupon.py "" ${OUT}/single_scale.k ${SOURCE}/single_scale.k)
require_generated(${PYTHON} ${SOURCE}/make_coupon.py --two-scale ${OUT}/two_scale.k ${SOURCE}/two_scale.k)
execute_process(COMMAND ${TWOSCALE} run ${SOURCE}/two_scale.k -o ${OUT}/results --end-time ${END_TIME} --quiet RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "twoscale run stopped with exit code ${rc}: see ${OUT}/results/messages.log")
endif()
file(READ ${OUT}/results/messages.log log)
if(NOT log MATCHES "coupling 1: meso domain 1, 306 points slaved to shells")
  message(FATAL_ERROR "expected 306 coupling points in messages.log:\n${log}")
endif()
