*KEYWORD
$ a deck cut off inside *NODE: nodes, no elements
*CONTROL_TERMINATION
       1.0
*NODE
       1             0.0             0.0             0.0
       2             1.0             0.0             0.0
