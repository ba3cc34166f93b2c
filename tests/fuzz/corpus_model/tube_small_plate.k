*KEYWORD
*TITLE
Square steel tube 40 x 40 x 150 mm, 1 mm wall, crushed at 10 m/s (units mm, ms, g, N, MPa)
$
$ Design parameters: change them here, every card below follows.
*PARAMETER
R     wall       1.0
R    speed      10.0
R   t_stop       3.0
I     nip          5
*PARAMETER_EXPRESSION
R   crush      speed*t_stop
$
*CONTROL_TERMINATION
$#  endtim    endcyc     dtmin    endeng    endmas
   &t_stop
*CONTROL_TIMESTEP
$#  dtinit    tssfac      isdo    tslimt     dt2ms      lctm     erode     ms1st
       0.0       0.9
*DATABASE_GLSTAT
$#      dt
      0.01
*DATABASE_NODOUT
      0.01
*DATABASE_BINARY_D3PLOT
       0.1
*DATABASE_HISTORY_NODE
         6
*PART
$#                                                                       heading
tube
$#     pid     secid       mid     eosid      hgid      grav    adpopt      tmid
         1         1         1
*SECTION_SHELL_TITLE
Belytschko-Lin-Tsay, five points through the thickness
$#   secid    elform      shrf       nip     propt        qr     icomp     setyp
         1         2    0.8333      &nip
$#      t1        t2        t3        t4
     &wall     &wall     &wall     &wall
*MAT_PLASTIC_KINEMATIC_TITLE
mild steel, bilinear, isotropic hardening
$#     mid        ro         e        pr      sigy      etan      beta
         1   7.85e-3  210000.0       0.3     200.0   20000.0       1.0
*BOUNDARY_SPC_SET
$#    nsid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         1         0         1         1         1         1         1         1
*BOUNDARY_PRESCRIBED_MOTION_SET
$#    nsid       dof       vad      lcid        sf       vid     death     birth
         2         3         0         1   -&speed
*DEFINE_CURVE_TITLE
unit velocity
$#    lcid      sidr       sfa       sfo      offa      offo    dattyp
         1
$#                a1                  o1
                 0.0                 1.0
               100.0                 1.0
*SET_PART_LIST
$#     sid
         1
         1
*CONTACT_AUTOMATIC_SINGLE_SURFACE
$#    ssid      msid     sstyp     mstyp
         1         0         2
$#      fs        fd        dc        vc       vdc    penchk        bt        dt
       0.1
$#     sfs       sfm       sst       mst
       1.0       1.0
$
$ The mesh lives in its own file, as a pre-processor writes it.
*NODE
       1             0.0             0.0             0.0
       2            10.0             0.0             0.0
       3            20.0             0.0             0.0
       4            30.0             0.0             0.0
       5            40.0             0.0             0.0
       6             0.0            10.0             0.0
       7            10.0            10.0             0.0
       8            20.0            10.0             0.0
       9            30.0            10.0             0.0
      10            40.0            10.0             0.0
      11             0.0            20.0             0.0
      12            10.0            20.0             0.0
      13            20.0            20.0             0.0
      14            30.0            20.0             0.0
      15            40.0            20.0             0.0
      16             0.0            30.0             0.0
      17            10.0            30.0             0.0
      18            20.0            30.0             0.0
      19            30.0            30.0             0.0
      20            40.0            30.0             0.0
*ELEMENT_SHELL
       1       1       1       2       7       6
       2       1       2       3       8       7
       3       1       3       4       9       8
       4       1       4       5      10       9
       5       1       6       7      12      11
       6       1       7       8      13      12
       7       1       8       9      14      13
       8       1       9      10      15      14
       9       1      11      12      17      16
      10       1      12      13      18      17
      11       1      13      14      19      18
      12       1      14      15      20      19
*SET_NODE_LIST
         1
         1         2         3         4         5
*SET_NODE_LIST
         2
        16        17        18        19        20
*END
