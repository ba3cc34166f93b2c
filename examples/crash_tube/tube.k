*KEYWORD
*TITLE
Crash tube of two hat sections, flanges joined by five pairs of joints (units mm, ms, g, N, MPa)
$
$ The paper's crash tube (Section 4.3): two 1 mm steel hat sections whose flanges overlap, one
$ end clamped, the other driven into the tube at constant speed, self-contact on. The joints are
$ not here: jointgen adds them from joints.csv (see README.md). Mesh and crush trigger in
$ tube_mesh.k (written by make_tube.py).
*PARAMETER
R    speed      10.0
R   t_stop       1.0
*CONTROL_TERMINATION
$#  endtim    endcyc     dtmin    endeng    endmas
   &t_stop
*CONTROL_TIMESTEP
$#  dtinit    tssfac      isdo    tslimt     dt2ms      lctm     erode     ms1st
       0.0       0.9
*CONTROL_SHELL
$#  wrpang     esort     irnxx    istupd
      20.0         0        -1         1
$ Torn particles' steep gradients would cut the joints' step: mass on them holds it at half
$ the first, within 5 % of each joint's mass (messages.log reports what was added).
*CONTROL_TWOSCALE
$#   tssfm     nsmax     nsfix      dist     msfac     msmax
       0.0      1000         0         0       0.5      0.05
*DATABASE_GLSTAT
$#      dt
      0.01
*DATABASE_BNDOUT
      0.01
*DATABASE_BINARY_D3PLOT
       0.1
*PART
$#                                                                       heading
upper hat section
$#     pid     secid       mid     eosid      hgid      grav    adpopt      tmid
         1         1         1
*PART
lower hat section
         2         1         1
*SECTION_SHELL_TITLE
Belytschko-Tsay, five Gauss points
$#   secid    elform      shrf       nip     propt   qr/irid     icomp     setyp
         1         2    0.8333         5
$#      t1        t2        t3        t4      nloc     marea      idof    edgset
       1.0       1.0       1.0       1.0
*MAT_PLASTIC_KINEMATIC_TITLE
steel of the paper's joints (Section 4.2): yield 200 MPa, kinematic hardening Et = 20 GPa
$#     mid        ro         e        pr      sigy      etan      beta
         1   7.85e-3  210000.0       0.3     200.0   20000.0       0.0
*BOUNDARY_SPC_SET
$#    nsid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         1         0         1         1         1         1         1         1
*BOUNDARY_SPC_SET
         2         0         1         1         0         1         1         1
*BOUNDARY_PRESCRIBED_MOTION_SET
$#    nsid       dof       vad      lcid        sf       vid     death     birth
         2         3         0         1   -&speed
*DEFINE_CURVE_TITLE
unit velocity, ramped over 0.01 ms
$#    lcid      sidr       sfa       sfo      offa      offo    dattyp
         1
$#                a1                  o1
               0.0                 0.0
              0.01                 1.0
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
