// The keywords the library knows, as data. Layouts follow the LS-DYNA Keyword User's Manual
// (card order, field order, small-format widths, defaults); see docs/keywords.md for the list and
// the sources. Adding a keyword is adding an entry here: name, option suffixes, cards.
//
// Card spec: `name:TW[=default]`, T = i (integer), r (real), a (text), W = width (default 10).

#include <cmath>

#include "keyword/schema.hpp"

namespace keyword {
namespace {

OptionSchema title_option() { return {"TITLE", {card("title:a80")}}; }
OptionSchema id_option() { return {"ID", {card("id:i heading:a70")}}; }

CardSchema optional_card(std::string_view spec) {
  CardSchema c = card(spec);
  c.optional = true;
  return c;
}

CardSchema conditional_card(std::string_view spec, bool (*condition)(std::span<const CardRecord>)) {
  CardSchema c = card(spec);
  c.condition = condition;
  return c;
}

KeywordSchema keyword(std::string name, std::vector<OptionSchema> options, std::vector<CardSchema> cards,
                      int repeat_from = -1, std::vector<std::string> aliases = {}) {
  KeywordSchema k;
  k.name = std::move(name);
  k.aliases = std::move(aliases);
  k.options = std::move(options);
  k.cards = std::move(cards);
  k.repeat_from = repeat_from;
  return k;
}

// A list card of eight ids that repeats to the end of the keyword (*SET_*_LIST, history lists).
CardSchema id_list(const char* prefix, int width = 10) {
  std::string spec;
  for (int i = 1; i <= 8; ++i)
    spec += std::string(prefix) + std::to_string(i) + ":i" + std::to_string(width) + ' ';
  return card(spec);
}

// Prescribed motion: card 2 exists only for the relative-displacement DOFs and for VAD = 4.
bool prescribed_motion_has_card2(std::span<const CardRecord> group) {
  const auto dof = std::abs(group.back().integer("dof"));
  return dof == 9 || dof == 10 || dof == 11 || group.back().integer("vad") == 4;
}

std::vector<CardSchema> prescribed_motion_cards(const char* target) {
  return {card(std::string(target) + ":i dof:i=0 vad:i=0 lcid:i sf:r=1.0 vid:i=0 death:r=1e28 birth:r=0"),
          conditional_card("offset1:r=0 offset2:r=0 lrb:i=0 node1:i=0 node2:i=0",
                           prescribed_motion_has_card2)};
}

std::vector<CardSchema> database_ascii_cards() { return {card("dt:r=0 binary:i=0 lcur:i=0 ioopt:i=1")}; }

std::vector<KeywordSchema> builtin_schemas() {
  std::vector<KeywordSchema> k;
  k.push_back(keyword("TITLE", {}, {card("title:a80")}));

  // Mesh tables: read by the fast path into Deck::mesh(), described here for writing and checks.
  k.push_back(keyword("NODE", {}, {card("nid:i8 x:r16=0 y:r16=0 z:r16=0 tc:i8=0 rc:i8=0")}, 0));
  const char* element_row = "eid:i8 pid:i8 n1:i8 n2:i8 n3:i8 n4:i8 n5:i8 n6:i8 n7:i8 n8:i8";
  k.push_back(keyword("ELEMENT_SHELL", {}, {card(element_row)}, 0));
  k.push_back(keyword(
      "ELEMENT_SHELL_THICKNESS", {},
      {card(element_row), card("thic1:r16=0 thic2:r16=0 thic3:r16=0 thic4:r16=0 beta:r16=0"),
       conditional_card("thic5:r16=0 thic6:r16=0 thic7:r16=0 thic8:r16=0",
                        [](std::span<const CardRecord> g) { return g.front().integer("n5") != 0; })},
      0));
  k.push_back(keyword("ELEMENT_SOLID", {}, {card(element_row)}, 0));

  k.push_back(keyword("PART", {},
                      {card("heading:a70"),
                       card("pid:i secid:i mid:i eosid:i=0 hgid:i=0 grav:i=0 adpopt:i tmid:i=0")},
                      0));
  k.push_back(keyword(
      "SECTION_SHELL", {title_option()},
      {card("secid:i elform:i=2 shrf:r=1.0 nip:i=2 propt:i=1 qr:i=0 icomp:i=0 setyp:i=1"),
       card("t1:r=0 t2:r=0 t3:r=0 t4:r=0 nloc:r=0 marea:r=0 idof:r=0 edgset:i=0"),
       conditional_card("b1:r=0 b2:r=0 b3:r=0 b4:r=0 b5:r=0 b6:r=0 b7:r=0 b8:r=0",
                        [](std::span<const CardRecord> g) { return g.front().integer("icomp") == 1; })}));
  const char* solid_card1 = "secid:i elform:i=1 aet:i=0 unused1:i unused2:i unused3:i cohoff:r gaskett:r";
  k.push_back(keyword("SECTION_SOLID", {title_option()}, {card(solid_card1)}));
  k.push_back(keyword("SECTION_SOLID_SPG", {title_option()},
                      {card(solid_card1),
                       card("dx:r dy:r dz:r ispline:i=0 kernel:i=0 unused:r smstep:i msc:r"),
                       card("idam:i=1 fs:r=1e11 stretch:r itb:i msfac:r isc:r boxid:i pdamp:r=-0.001")}));

  k.push_back(keyword("MAT_ELASTIC", {title_option()},
                      {card("mid:i ro:r e:r pr:r da:r=0 db:r=0 k:r=0 unused:r"),
                       conditional_card("efunc:a cnvt:r=0.001 iterlm:i=3",
                                        [](std::span<const CardRecord> g) { return g.front().real("e") < 0; })},
                      -1, {"MAT_001"}));
  k.push_back(keyword("MAT_PLASTIC_KINEMATIC", {title_option()},
                      {card("mid:i ro:r e:r pr:r sigy:r etan:r=0 beta:r=0"),
                       optional_card("src:r=0 srp:r=0 fs:r=0 vp:r=0")},
                      -1, {"MAT_003"}));
  k.push_back(keyword("MAT_PIECEWISE_LINEAR_PLASTICITY", {title_option()},
                      {card("mid:i ro:r e:r pr:r sigy:r etan:r=0 fail:r=1e21 tdel:r=0"),
                       optional_card("c:r=0 p:r=0 lcss:i=0 lcsr:i=0 vp:r=0 unused:r rfiltf:r=0"),
                       optional_card("eps1:r eps2:r eps3:r eps4:r eps5:r eps6:r eps7:r eps8:r"),
                       optional_card("es1:r es2:r es3:r es4:r es5:r es6:r es7:r es8:r")},
                      -1, {"MAT_024"}));
  k.push_back(keyword("MAT_RIGID", {title_option()},
                      {card("mid:i ro:r e:r pr:r n:r=0 couple:r=0 m:r=0 alias:a"),
                       optional_card("cmo:r=0 con1:r=0 con2:r=0"),
                       optional_card("lco_or_a1:r=0 a2:r=0 a3:r=0 v1:r=0 v2:r=0 v3:r=0")},
                      -1, {"MAT_020"}));

  k.push_back(keyword("SET_NODE_LIST", {title_option()},
                      {card("sid:i da1:r=0 da2:r=0 da3:r=0 da4:r=0 solver:a=MECH its:i=1"), id_list("nid")}, 1));
  k.push_back(keyword("SET_PART_LIST", {title_option()},
                      {card("sid:i da1:r=0 da2:r=0 da3:r=0 da4:r=0 solver:a=MECH"), id_list("pid")}, 1));
  k.push_back(keyword("SET_SHELL_LIST", {title_option()},
                      {card("sid:i da1:r=0 da2:r=0 da3:r=0 da4:r=0"), id_list("eid")}, 1));
  k.push_back(keyword("SET_SOLID", {title_option()}, {card("sid:i solver:a=MECH"), id_list("k")}, 1));

  k.push_back(keyword("BOUNDARY_PRESCRIBED_MOTION_NODE", {id_option()}, prescribed_motion_cards("nid"), 0));
  k.push_back(keyword("BOUNDARY_PRESCRIBED_MOTION_SET", {id_option()}, prescribed_motion_cards("nsid"), 0));
  k.push_back(keyword("BOUNDARY_PRESCRIBED_MOTION_RIGID", {id_option()}, prescribed_motion_cards("pid"), 0));
  const char* spc_dofs = " cid:i=0 dofx:i=0 dofy:i=0 dofz:i=0 dofrx:i=0 dofry:i=0 dofrz:i=0";
  k.push_back(keyword("BOUNDARY_SPC_NODE", {id_option()}, {card(std::string("nid:i") + spc_dofs)}, 0));
  k.push_back(keyword("BOUNDARY_SPC_SET", {id_option()}, {card(std::string("nsid:i") + spc_dofs)}, 0));

  k.push_back(keyword("INITIAL_VELOCITY", {},
                      {card("nsid:i nsidex:i=0 boxid:i=0 irigid:i=0 icid:i=0"),
                       card("vx:r=0 vy:r=0 vz:r=0 vxr:r=0 vyr:r=0 vzr:r=0"),
                       conditional_card("vxe:r=0 vye:r=0 vze:r=0 vxre:r=0 vyre:r=0 vzre:r=0",
                                        [](std::span<const CardRecord> g) { return g.front().integer("nsidex") > 0; })}));
  k.push_back(keyword("INITIAL_VELOCITY_NODE", {},
                      {card("nid:i vx:r=0 vy:r=0 vz:r=0 vxr:r=0 vyr:r=0 vzr:r=0 icid:i=0")}, 0));
  k.push_back(keyword("INITIAL_VELOCITY_GENERATION", {},
                      {card("id:i styp:i omega:r=0 vx:r=0 vy:r=0 vz:r=0 ivatn:i=0 icid:i=0"),
                       card("xc:r=0 yc:r=0 zc:r=0 nx:r=0 ny:r=0 nz:r=0 phase:i=0 irigid:i=0")},
                      0));

  k.push_back(keyword("DEFINE_CURVE", {title_option()},
                      {card("lcid:i sidr:i=0 sfa:r=1.0 sfo:r=1.0 offa:r=0 offo:r=0 dattyp:i=0 lcint:i=0"),
                       card("a1:r20=0 o1:r20=0")},
                      1));

  k.push_back(keyword("CONSTRAINED_EXTRA_NODES_SET", {}, {card("pid:i nsid:i iflag:i=0")}, 0));
  k.push_back(keyword("CONSTRAINED_EXTRA_NODES_NODE", {}, {card("pid:i nid:i iflag:i=0")}, 0));
  k.push_back(keyword("CONSTRAINED_NODAL_RIGID_BODY", {title_option()},
                      {card("pid:i cid:i=0 nsid:i pnode:i=0 iprt:i=0 drflag:i=0 rrflag:i=0")}, 0));

  k.push_back(keyword("CONTROL_TERMINATION", {},
                      {card("endtim:r=0 endcyc:i=0 dtmin:r=0 endeng:r=0 endmas:r=1e8 nosol:i=0")}));
  k.push_back(keyword("CONTROL_TIMESTEP", {},
                      {card("dtinit:r=0 tssfac:r=0.9 isdo:i=0 tslimt:r=0 dt2ms:r=0 lctm:i=0 erode:i=0 ms1st:i=0"),
                       optional_card("dt2msf:r dt2mslc:i imscl:i unused1:i unused2:i rmscl:r=0 emscl:r=0 ihdo:i=0"),
                       optional_card("rmavg:r igado:i=0 dtusr:r dtdynv:i")}));
  k.push_back(keyword("CONTROL_HOURGLASS", {}, {card("ihq:i=1 qh:r=0.1")}));
  k.push_back(keyword("CONTROL_BULK_VISCOSITY", {}, {card("q1:r=1.5 q2:r=0.06 type:i=1 btype:i=0 tstype:i=0")}));
  k.push_back(keyword(
      "CONTROL_SHELL", {},
      {card("wrpang:r=20 esort:i=0 irnxx:i=-1 istupd:i=0 theory:i=2 bwc:i=2 miter:i=1 proj:i=0"),
       optional_card("rotascl:r=1 intgrd:i=0 lamsht:i=0 cstyp6:i=1 thshel:i=0"),
       optional_card("pstupd:i=0 sidt4tu:i=0 cntco:i=0 itsflg:i=0 irquad:i=3 w_mode:r stretch:r icrq:i=0"),
       optional_card("nfail1:i nfail4:i psnfail:i=0 keepcs:i=0 delfr:i=0 drcpsid:i=0 drcprm:r=1 intperr:i=0"),
       optional_card("drcmth:i=0 lispsid:i=0 nlocdt:i=0 iswshl:i=0")}));
  k.push_back(keyword("HOURGLASS", {title_option()},
                      {card("hgid:i ihq:i=0 qm:r=0.1 ibq:i q1:r=1.5 q2:r=0.06 qb:r=0.1 qw:r=0.1")}));

  // The automatic contacts share their cards (the single surface's MSID and MSTYP unused).
  auto contact_cards = [] {
    return std::vector{card("ssid:i=0 msid:i=0 sstyp:i=0 mstyp:i=0 sboxid:i=0 mboxid:i=0 spr:i=0 mpr:i=0"),
       card("fs:r=0 fd:r=0 dc:r=0 vc:r=0 vdc:r=0 penchk:i=0 bt:r=0 dt:r=1e20"),
       card("sfs:r=1 sfm:r=1 sst:r mst:r sfst:r=1 sfmt:r=1 fsf:r=1 vsf:r=1"),
       optional_card("soft:i=0 sofscl:r=0.1 lcidab:i=0 maxpar:r=1.025 sbopt:i=2 depth:i=2 bsort:i frcfrq:i=1"),
       optional_card("penmax:r=0 thkopt:i=0 shlthk:i=0 snlog:i=0 isym:i=0 i2d3d:i=0 sldthk:r=0 sldstf:r=0"),
       optional_card("igap:i=1 ignore:i=0 dprfac:r=0 dtstif:r=0 edgek:r=0 unused:r flangl:r=0 cid_rcf:i=0"),
       optional_card("q2tri:i=0 dtpchk:r=0 sfnbr:r=0 fnlscl:r=0 dnlscl:r=0 tcso:i=0 tiedid:i=0 shledg:i=0")};
  };
  k.push_back(keyword("CONTACT_AUTOMATIC_SINGLE_SURFACE", {id_option()}, contact_cards()));
  k.push_back(keyword("CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", {id_option()}, contact_cards()));

  // The project's two-scale keywords (LS-DYNA has none for this; docs/keywords.md documents
  // every field): meso domains, their immersed coupling to shells, and the subcycling control.
  k.push_back(keyword("TWOSCALE_MESO_DOMAIN", {title_option()}, {card("did:i psid:i tssfm:r=0 rank:i=0")}));
  k.push_back(keyword("TWOSCALE_COUPLING_SHELL", {title_option()},
                      {card("cid:i did:i ssid:i nsid:i=0 tol:r=0 irot:i=1 ithk:i=1"),
                       optional_card("start:r=0 end:r=1e20")}));
  k.push_back(keyword("CONTROL_TWOSCALE", {}, {card("tssfm:r=0 nsmax:i=1000 nsfix:i=0 dist:i=0 msfac:r=0 msmax:r=0.05")}));
  k.push_back(keyword("TWOSCALE_FASTENER_CONTACT", {title_option()},
                      {card("pid:i nsid:i fric:r=0.2 sfs:r=1 preload:r=0 tpre:r=0"), card("xc:r=0 yc:r=0 zc:r=0 ax:r=0 ay:r=0 az:r=1"),
                       card("rs:r zs1:r zs2:r rh:r=0 zh:r=0 rn:r=0 zn:r=0 re:r=0")}));

  k.push_back(keyword("DATABASE_BINARY_D3PLOT", {},
                      {card("dt:r=0 lcdt:i=0 beam:i=0 npltc:i=0 psetid:i=0"),
                       optional_card("ioopt:i=0 rate:r cutoff:r window:r type:i=0 pset:i=0")}));
  k.push_back(keyword("DATABASE_GLSTAT", {}, database_ascii_cards()));
  k.push_back(keyword("DATABASE_BNDOUT", {}, database_ascii_cards()));
  k.push_back(keyword("DATABASE_NODOUT", {}, {card("dt:r=0 binary:i=0 lcur:i=0 ioopt:i=1 dthf:r=0 binhf:i=0")}));
  k.push_back(keyword("DATABASE_HISTORY_NODE", {}, {id_list("id")}, 0));
  k.push_back(keyword("DATABASE_HISTORY_NODE_SET", {}, {id_list("id")}, 0));
  return k;
}

}  // namespace

const SchemaRegistry& SchemaRegistry::builtin() {
  static const SchemaRegistry registry(builtin_schemas());
  return registry;
}

}  // namespace keyword
