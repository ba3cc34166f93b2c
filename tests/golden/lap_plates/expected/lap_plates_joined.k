*KEYWORD
$ written by jointgen: 3 connections realized, 0 failed, 0 unsupported (see the connections report)
$ the user's deck, untouched
*INCLUDE
../lap_plates.k
$ bolt M6 1
*INCLUDE
lap_plates_joined.joints/joint_1.k
$ screw M5 2
*INCLUDE
lap_plates_joined.joints/joint_2.k
$ weld 5 3
*INCLUDE
lap_plates_joined.joints/joint_3.k
*END
