*KEYWORD
*TITLE
Square steel tube 40 x 40 x 150 mm, 1 mm wall, axial crush at 10 m/s (units mm, ms, g, N, MPa)
$
$ The tube of Abramowicz and Jones (1984) at c/h = 40: mild steel, the driven end pushed 60 mm
$ into the tube at constant speed, the other end clamped, self-contact on. The mesh and the crush
$ trigger are in tube_mesh.k (written by make_tube.py).
*PARAMETER
R    speed      10.0
R   t_stop       6.0
*CONTROL_TERMINATION
$#  endtim    endcyc     dtmin    endeng    endmas
   &t_stop
*CONTROL_TIMESTEP
$#  dtinit    tssfac      isdo    tslimt     dt2ms      lctm     erode     ms1st
       0.0       0.9
*DATABASE_GLSTAT
$#      dt
      0.01
*DATABASE_BNDOUT
      0.01
*DATABASE_NODOUT
      0.05
*DATABASE_BINARY_D3PLOT
       0.2
*DATABASE_HISTORY_NODE
$ the driven end, then the middle of one wall (y = -20) every 10 mm from z = 10 to z = 140
      6001
       411       811      1211      1611      2011      2411      2811      3211
      3611      4011      4411      4811      5211      5611
*PART
$#                                                                       heading
tube wall
$#     pid     secid       mid     eosid      hgid      grav    adpopt      tmid
         1         1         1         0         0         0         0         0
*SECTION_SHELL_TITLE
Belytschko-Lin-Tsay, five Gauss points
$#   secid    elform      shrf       nip     propt   qr/irid     icomp     setyp
         1         2    0.8333         5
$#      t1        t2        t3        t4      nloc     marea      idof    edgset
       1.0       1.0       1.0       1.0
*MAT_PIECEWISE_LINEAR_PLASTICITY_TITLE
mild steel: yield 250 MPa, hardening to 350 MPa at 20 % plastic strain, then flat
$#     mid        ro         e        pr      sigy      etan      fail      tdel
         1   7.85e-3  210000.0       0.3     250.0       0.0       0.0       0.0
$#       c         p      lcss      lcsr        vp
       0.0       0.0       100         0       0.0
$#    eps1      eps2      eps3      eps4      eps5      eps6      eps7      eps8
$#     es1       es2       es3       es4       es5       es6       es7       es8
*DEFINE_CURVE_TITLE
yield stress against effective plastic strain
$#    lcid      sidr       sfa       sfo      offa      offo    dattyp
       100
$#                a1                  o1
               0.0               250.0
               0.2               350.0
               2.0               350.0
*BOUNDARY_SPC_SET
$#    nsid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         1         0         1         1         1         1         1         1
*BOUNDARY_SPC_SET
         2         0         1         1         0         1         1         1
*BOUNDARY_PRESCRIBED_MOTION_SET
$#    nsid       dof       vad      lcid        sf       vid     death     birth
         2         3         0         1   -&speed
*DEFINE_CURVE_TITLE
unit velocity
$#    lcid      sidr       sfa       sfo      offa      offo    dattyp
         1
$#                a1                  o1
               0.0                 1.0
            1000.0                 1.0
*CONTACT_AUTOMATIC_SINGLE_SURFACE
$#    ssid      msid     sstyp     mstyp    sboxid    mboxid       spr       mpr
         0         0         2
$#      fs        fd        dc        vc       vdc    penchk        bt        dt
       0.2       0.2
$#     sfs       sfm       sst       mst      sfst      sfmt       fsf       vsf

*INCLUDE
tube_mesh.k
*END
