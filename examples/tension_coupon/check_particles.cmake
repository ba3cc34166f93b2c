# Runs TWOSCALE on the coupon DECK into OUT for END_TIME, then reads the particle output back with
# h5dump (an independent HDF5 reader): 2,601 particles; in frame 1, before any plastic strain,
# the lattice's own bond counts with DX = 1.5 on a box support (a corner particle of the SPG zone
# reaches its 2 x 2 x 2 block, 7 bonds; the next one along an edge 2 x 2 x 3, 11 bonds); and no
# particle flagged failed.
execute_process(COMMAND ${TWOSCALE} run ${DECK} -o ${OUT} --end-time ${END_TIME} --quiet RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "twoscale run failed (${rc})")
endif()
function(dump dataset out)
  execute_process(COMMAND h5dump -d ${dataset} ${ARGN} ${OUT}/fields.h5 OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "h5dump cannot read ${dataset} in ${OUT}/fields.h5")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
dump(/mesh/particle_node header -H)
if(NOT header MATCHES "SIMPLE { \\( 2601 \\)")
  message(FATAL_ERROR "expected 2601 particles:\n${header}")
endif()
dump(/frames/1/particle_intact_bonds bonds -s 0 -c 2)
if(NOT bonds MATCHES "\\(0\\): 7, 11")
  message(FATAL_ERROR "expected 7 and 11 intact bonds at the first two particles:\n${bonds}")
endif()
dump(/frames/1/particle_failed failed)
string(REGEX MATCH "DATA {.*}" data "${failed}")
string(REGEX REPLACE "\\([0-9]+\\):" "" values "${data}")  # drop h5dump's "(index):" labels
if(values MATCHES "[1-9]" OR NOT values MATCHES "0")
  message(FATAL_ERROR "a particle is flagged failed (or no flags were read):\n${data}")
endif()
