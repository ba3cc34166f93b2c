*KEYWORD
*TITLE
meso block coupled to a shell plate
*CONTROL_TERMINATION
      0.01
*NODE
       1             0.0             0.0             0.0
       2             1.0             0.0             0.0
       3             2.0             0.0             0.0
       4             0.0             1.0             0.0
       5             1.0             1.0             0.0
       6             2.0             1.0             0.0
       7             0.0             2.0             0.0
       8             1.0             2.0             0.0
       9             2.0             2.0             0.0
*ELEMENT_SHELL
       1       1       1       2       5       4
       2       1       2       3       6       5
       3       1       4       5       8       7
       4       1       5       6       9       8
*NODE
     101             0.5             0.5             0.0
     102             1.5             0.5             0.0
     103             0.5             1.5             0.0
     104             1.5             1.5             0.0
     105             0.5             0.5             1.0
     106             1.5             0.5             1.0
     107             0.5             1.5             1.0
     108             1.5             1.5             1.0
*ELEMENT_SOLID
       1       2     101     102     104     103     105     106     108     107
*PART
plate
         1         1         1
*SECTION_SHELL
         1         2       1.0         3
       1.0       1.0       1.0       1.0
*PART
block
         2         2         1
*SECTION_SOLID
         2         1
*MAT_PLASTIC_KINEMATIC
         1   0.00785  210000.0       0.3     200.0    2000.0       0.5
*SET_PART_LIST
         1
         2
*SET_PART_LIST
         2
         1
*SET_NODE_LIST
         1
       101       102       103       104
*TWOSCALE_MESO_DOMAIN
         1         1
*TWOSCALE_COUPLING_SHELL
         1         1         2         1
*CONTROL_TWOSCALE
       0.0      1000         0         0
*BOUNDARY_SPC_NODE
         1         0         1         1         1         1         1         1
*DATABASE_GLSTAT
     0.001
*END
