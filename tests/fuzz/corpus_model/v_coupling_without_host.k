*KEYWORD
*TITLE
a meso block 5 mm above its host shell: its coupling points find no host (an input error)
*CONTROL_TERMINATION
      0.01
*NODE
       1             0.0             0.0             0.0
       2             1.0             0.0             0.0
       3             1.0             1.0             0.0
       4             0.0             1.0             0.0
     101             0.0             0.0             5.0
     102             1.0             0.0             5.0
     103             1.0             1.0             5.0
     104             0.0             1.0             5.0
     105             0.0             0.0             6.0
     106             1.0             0.0             6.0
     107             1.0             1.0             6.0
     108             0.0             1.0             6.0
*ELEMENT_SHELL
       1       1       1       2       3       4
*ELEMENT_SOLID
       1       2     101     102     103     104     105     106     107     108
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
*MAT_ELASTIC
         1   7.85e-3  210000.0       0.3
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
*END
