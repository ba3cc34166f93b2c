*KEYWORD
*CONTROL_TERMINATION
       1.0
*INCLUDE_TRANSFORM
plate_in_tension.inc
$#  idnoff    ideoff    idpoff    idmoff    idsoff    idfoff    iddoff
         0         0         0         0         0         0         0
$#  idroff
         0
$#  fctmas    fcttim    fctlen
       1.0       1.0       1.0
$#  tranid
         4
*END
