*KEYWORD
*TITLE
a contact type the solver does not have: input error, nothing run
*CONTROL_TERMINATION
       1.0
*CONTROL_TIMESTEP
       0.0       0.9
*DATABASE_GLSTAT
      0.01
*DATABASE_BNDOUT
      0.01
*DATABASE_HISTORY_NODE
         2
*DATABASE_NODOUT
      0.01
*NODE
       1             0.0             0.0             0.0
       2            10.0             0.0             0.0
       3            10.0            10.0             0.0
       4             0.0            10.0             0.0
*ELEMENT_SHELL
       1       1       1       2       3       4
*PART
plate
         1         1         1
*SECTION_SHELL
         1         2    0.8333         5
       1.0       1.0       1.0       1.0
*MAT_PLASTIC_KINEMATIC
         1   7.85e-3  210000.0       0.3     200.0    2000.0       0.0
*SET_NODE_LIST
         1
         1         4
*SET_NODE_LIST
         2
         2         3
*BOUNDARY_SPC_SET
         1         0         1         0         1         1         1         1
*BOUNDARY_SPC_NODE
         1         0         0         1         0
*BOUNDARY_PRESCRIBED_MOTION_SET
         2         1         0         1       1.0
*DEFINE_CURVE
         1
                 0.0                 0.2
                 1.0                 0.2
*CONTACT_AUTOMATIC_NODES_TO_SURFACE
         0         0         5


*END
