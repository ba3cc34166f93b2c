*KEYWORD
*CONTROL_TERMINATION
       1.0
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
*ELEMENT_SHELL_THICKNESS
       3       2       1       2       5       4
             1.1             1.2             1.3             1.4
*PART
one
         1         1         1         0         7
*PART
two
         2         1         1         0         0
*SECTION_SHELL
         1         2       1.0         3
       1.0
*HOURGLASS
         7         4      0.05
*CONTROL_HOURGLASS
         5      0.07
*CONTROL_SHELL
      20.0
       1.0         1
*CONTROL_BULK_VISCOSITY
       1.5      0.06
*CONTROL_TIMESTEP
       0.0       0.9
*MAT_PIECEWISE_LINEAR_PLASTICITY
         1   0.00785  210000.0       0.3
         0         0         5
*DEFINE_CURVE
         5         0       1.0       2.0
                 0.0               100.0
                 0.1               150.0
*DATABASE_HISTORY_NODE_SET
         9
*SET_NODE_LIST
         9
         1         2
*DATABASE_NODOUT
      0.01
*DATABASE_BINARY_D3PLOT
       0.1
*END
