*KEYWORD
*CONTROL_TERMINATION
       0.1
*NODE
       1             0.0             0.0             0.0
       2             1.0             0.0             0.0
       3             2.0             0.0             0.0
       4             0.0             1.0             0.0
       5             1.0             1.0             0.0
       6             2.0             1.0             0.0
*ELEMENT_SHELL
       1       1       1       2       5       4
       2       1       2       3       6       5
*NODE
      11             0.0             0.0             1.0
      12             1.0             0.0             1.0
      13             2.0             0.0             1.0
      14             0.0             1.0             1.0
      15             1.0             1.0             1.0
      16             2.0             1.0             1.0
*ELEMENT_SHELL
      11       2      11      12      15      14
      12       2      12      13      16      15
*NODE
      21             5.0             0.0             0.0
      22             5.0             1.0             0.0
*PART
rigid plate
         1         1         2
*PART
plate
         2         1         1
*SECTION_SHELL
         1         2       1.0         3
       1.0       1.0       1.0       1.0
*MAT_ELASTIC
         1   0.00785  210000.0       0.3
*MAT_RIGID
         2   0.00785  210000.0       0.3
       1.0       4.0       7.0
*CONSTRAINED_EXTRA_NODES_NODE
         1        21
*SET_NODE_LIST
         5
        22        11        12        13
*CONSTRAINED_NODAL_RIGID_BODY
        30         0         5
*BOUNDARY_PRESCRIBED_MOTION_RIGID
         1         3         0         1      -1.0
*DEFINE_CURVE
         1
                 0.0                 1.0
                 1.0                 1.0
*INITIAL_VELOCITY
         5
       0.0       0.0       1.0
*DATABASE_BNDOUT
      0.01
*END
