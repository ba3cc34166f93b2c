*KEYWORD
*CONTROL_TERMINATION
      0.01
*NODE
       1             0.0             0.0             0.0
       2             1.0             0.0             0.0
       3             2.0             0.0             0.0
       4             0.0             1.0             0.0
       5             1.0             1.0             0.0
       6             2.0             1.0             0.0
       7             0.0             0.0             1.0
       8             1.0             0.0             1.0
       9             2.0             0.0             1.0
      10             0.0             1.0             1.0
      11             1.0             1.0             1.0
      12             2.0             1.0             1.0
*ELEMENT_SOLID
       1       1       1       2       5       4       7       8      11      10
       2       1       2       3       6       5       8       9      12      11
*PART
spg
         1         1         1
*SECTION_SOLID_SPG
         1        47
       1.5       1.5       1.5         0         0                  15
         1       0.8                   3
*MAT_PLASTIC_KINEMATIC
         1   0.00785  210000.0       0.3     200.0    2000.0       0.5
*CONTROL_TWOSCALE
       0.0      1000         0         0       0.5      0.02
*INITIAL_VELOCITY_NODE
       1       1.0       0.0       0.0
*END
