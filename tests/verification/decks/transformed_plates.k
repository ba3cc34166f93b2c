*KEYWORD
*TITLE
a plate in tension and its copy, read through *INCLUDE_TRANSFORM 50 mm above it
$ The copy's ids are offset by 100 (nodes, elements, parts, materials, sets, curves; sections
$ through IDROFF), so both plates run side by side. plate_in_tension.inc is the plate of
$ single_shell_tension.k with its supports and its pull.
*CONTROL_TERMINATION
       1.0
*CONTROL_SHELL
$#  wrpang     esort     irnxx    istupd
      20.0         0        -1         1
*CONTROL_TIMESTEP
       0.0       0.9
*DATABASE_GLSTAT
      0.01
*DATABASE_HISTORY_NODE
         2       102
*DATABASE_NODOUT
      0.01
*INCLUDE
plate_in_tension.inc
*DEFINE_TRANSFORMATION
         1
TRANSL           0.0       0.0      50.0
*INCLUDE_TRANSFORM
plate_in_tension.inc
$#  idnoff    ideoff    idpoff    idmoff    idsoff    idfoff    iddoff
       100       100       100       100       100       100         0
$#  idroff
       100
$#  fctmas    fcttim    fctlen
       1.0       1.0       1.0
$#  tranid
         1
*END
