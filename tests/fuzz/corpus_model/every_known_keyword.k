*KEYWORD
*TITLE
every keyword the solver and jointgen read
*NODE
       1             0.0             0.0             0.0       7       0
       2            10.0             0.0             0.0
       3            10.0            10.0             0.0
       4             0.0            10.0             0.0
       5             0.0             0.0            10.0
       6            10.0             0.0            10.0
       7            10.0            10.0            10.0
       8             0.0            10.0            10.0
*ELEMENT_SHELL
     101       1       1       2       3       4
*ELEMENT_SHELL_THICKNESS
     102       1       1       2       3
             1.1             1.2             1.3             1.4
*ELEMENT_SOLID
     201       2       1       2       3       4       5       6       7       8
*PART
plate
         1         1         1         0         3
block
         2         2         2
*SECTION_SHELL_TITLE
shell section
         1         2    0.8333         5
       1.5       1.5       1.5       1.5
*SECTION_SOLID
         2         1
*SECTION_SOLID_SPG
         3        47
       1.6       1.6       1.6         0         1                  15
         1       0.8                   3
*MAT_ELASTIC
         1   7.85e-3  210000.0       0.3
*MAT_PLASTIC_KINEMATIC
         2   7.85e-3  210000.0       0.3     200.0    2000.0       0.5
*MAT_PIECEWISE_LINEAR_PLASTICITY
         3   2.70e-3   70000.0      0.33     150.0                0.25
         0         0        11
*MAT_RIGID
         4   7.85e-3  210000.0       0.3
       1.0         7         7
*SET_NODE_LIST
        10
         1         2         3         4
*SET_PART_LIST
        11
         1         2
*SET_SHELL_LIST
        12
       101       102
*SET_SOLID
        13
       201
*BOUNDARY_PRESCRIBED_MOTION_NODE
         5         3         2        11      -1.0
*BOUNDARY_PRESCRIBED_MOTION_SET_ID
        21 pull top
        10         1         0        11       2.0
*BOUNDARY_PRESCRIBED_MOTION_RIGID
         4         7         2        11      0.01
*BOUNDARY_SPC_NODE
         1         0         1         1         1         0         0         0
*BOUNDARY_SPC_SET
        10         0         1         1         1         1         1         1
*INITIAL_VELOCITY
        10
      10.0       0.0      -5.0
*INITIAL_VELOCITY_NODE
         8       1.0       2.0       3.0
*INITIAL_VELOCITY_GENERATION
         2         2       0.0      12.5
       0.0       0.0       0.0       0.0       0.0       1.0
*DEFINE_CURVE_TITLE
ramp
        11         0       1.0       2.0
                 0.0                 0.0
                 1.0                 1.0
*CONSTRAINED_EXTRA_NODES_SET
         4        10
*CONSTRAINED_NODAL_RIGID_BODY
        30         0        10
*CONTROL_TERMINATION
      12.5
*CONTROL_TIMESTEP
       0.0      0.67                        1.0e-6
*CONTROL_HOURGLASS
         4      0.05
*CONTROL_SHELL
      20.0         0        -1         1         2
*HOURGLASS
         3         6       0.1
*CONTACT_AUTOMATIC_SINGLE_SURFACE
        11         0         2
       0.2       0.1
       1.0       1.0
*DATABASE_BINARY_D3PLOT
       0.5
*DATABASE_GLSTAT
      0.01
*DATABASE_NODOUT
      0.02
*DATABASE_HISTORY_NODE
         1         7
*DATABASE_HISTORY_NODE_SET
        10
*DATABASE_BNDOUT
      0.03
*END
