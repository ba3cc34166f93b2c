*KEYWORD
$ written by jointgen: 6 connections realized, 0 failed, 0 unsupported (see the connections report)
$ the user's deck, untouched
*INCLUDE
../hat_flange.k
$ weld 4 1
*INCLUDE
hat_flange_joined.joints/joint_1.k
$ weld 4 2
*INCLUDE
hat_flange_joined.joints/joint_2.k
$ weld 4 3
*INCLUDE
hat_flange_joined.joints/joint_3.k
$ weld 4 4
*INCLUDE
hat_flange_joined.joints/joint_4.k
$ weld 4 5
*INCLUDE
hat_flange_joined.joints/joint_5.k
$ weld 4 6
*INCLUDE
hat_flange_joined.joints/joint_6.k
*END
