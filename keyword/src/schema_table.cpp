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
OptionSchema id_option() { return {"ID", {card("id:i@other heading:a70")}}; }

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

// A list card of eight ids of one kind that repeats to the end of the keyword (*SET_*_LIST, history lists).
CardSchema id_list(const char* prefix, const char* kind, int width = 10) {
  std::string spec;
  for (int i = 1; i <= 8; ++i)
    spec += std::string(prefix) + std::to_string(i) + ":i" + std::to_string(width) + "@" + kind + ' ';
  return card(spec);
}

// Prescribed motion: card 2 exists only for the relative-displacement DOFs and for VAD = 4.
bool prescribed_motion_has_card2(std::span<const CardRecord> group) {
  const auto dof = std::abs(group.back().integer("dof"));
  return dof == 9 || dof == 10 || dof == 11 || group.back().integer("vad") == 4;
}

// `target` is the first field's spec ("nid:i@node"). SF and the offsets take the dimension of
// the motion (DOF, VAD), which the schema does not follow.
std::vector<CardSchema> prescribed_motion_cards(const std::string& target) {
  return {card(target + " dof:i=0 vad:i=0 lcid:i@curve sf:r=1.0 vid:i=0@define death:r=1e28~time birth:r=0~time"),
          conditional_card("offset1:r=0 offset2:r=0 lrb:i=0@part node1:i=0@node node2:i=0@node",
                           prescribed_motion_has_card2)};
}

std::vector<CardSchema> database_ascii_cards() { return {card("dt:r=0~time binary:i=0 lcur:i=0@curve ioopt:i=1")}; }

std::vector<KeywordSchema> builtin_schemas() {
  std::vector<KeywordSchema> k;
  k.push_back(keyword("TITLE", {}, {card("title:a80")}));

  // Mesh tables: read by the fast path into Deck::mesh(), described here for writing and checks.
  k.push_back(keyword("NODE", {}, {card("nid:i8@node x:r16=0~length^ y:r16=0~length^ z:r16=0~length^ tc:i8=0 rc:i8=0")}, 0));
  const char* element_row =
      "eid:i8@element pid:i8@part n1:i8@node n2:i8@node n3:i8@node n4:i8@node n5:i8@node n6:i8@node n7:i8@node n8:i8@node";
  k.push_back(keyword("ELEMENT_SHELL", {}, {card(element_row)}, 0));
  k.push_back(keyword(
      "ELEMENT_SHELL_THICKNESS", {},
      {card(element_row), card("thic1:r16=0~length thic2:r16=0~length thic3:r16=0~length thic4:r16=0~length beta:r16=0~1"),
       conditional_card("thic5:r16=0~length thic6:r16=0~length thic7:r16=0~length thic8:r16=0~length",
                        [](std::span<const CardRecord> g) { return g.front().integer("n5") != 0; })},
      0));
  k.push_back(keyword("ELEMENT_SOLID", {}, {card(element_row)}, 0));

  k.push_back(keyword("PART", {},
                      {card("heading:a70"),
                       card("pid:i@part secid:i@other mid:i@material eosid:i=0@material hgid:i=0@other grav:i=0 adpopt:i tmid:i=0@material")},
                      0));
  k.push_back(keyword(
      "SECTION_SHELL", {title_option()},
      {card("secid:i@other elform:i=2 shrf:r=1.0~1 nip:i=2 propt:i=1 qr:i=0@other icomp:i=0 setyp:i=1"),
       card("t1:r=0~length t2:r=0~length t3:r=0~length t4:r=0~length nloc:r=0~1 marea:r=0~mass_per_area idof:r=0~1 "
            "edgset:i=0@set"),
       conditional_card("b1:r=0~1 b2:r=0~1 b3:r=0~1 b4:r=0~1 b5:r=0~1 b6:r=0~1 b7:r=0~1 b8:r=0~1",
                        [](std::span<const CardRecord> g) { return g.front().integer("icomp") == 1; })}));
  const char* solid_card1 = "secid:i@other elform:i=1 aet:i=0 unused1:i unused2:i unused3:i cohoff:r~1 gaskett:r~length";
  k.push_back(keyword("SECTION_SOLID", {title_option()}, {card(solid_card1)}));
  k.push_back(keyword("SECTION_SOLID_SPG", {title_option()},
                      {card(solid_card1),
                       card("dx:r dy:r dz:r ispline:i=0 kernel:i=0 unused:r smstep:i msc:r"),
                       card("idam:i=1 fs:r=1e11 stretch:r itb:i msfac:r isc:r boxid:i pdamp:r=-0.001")}));

  k.push_back(keyword("MAT_ELASTIC", {title_option()},
                      {card("mid:i@material ro:r~density e:r~stress pr:r~1 da:r=0 db:r=0 k:r=0~stress unused:r"),
                       conditional_card("efunc:a cnvt:r=0.001 iterlm:i=3",
                                        [](std::span<const CardRecord> g) { return g.front().real("e") < 0; })},
                      -1, {"MAT_001"}));
  k.push_back(keyword("MAT_PLASTIC_KINEMATIC", {title_option()},
                      {card("mid:i@material ro:r~density e:r~stress pr:r~1 sigy:r~stress etan:r=0~stress beta:r=0~1"),
                       optional_card("src:r=0~rate srp:r=0~1 fs:r=0~1 vp:r=0~1")},
                      -1, {"MAT_003"}));
  k.push_back(keyword("MAT_PIECEWISE_LINEAR_PLASTICITY", {title_option()},
                      {card("mid:i@material ro:r~density e:r~stress pr:r~1 sigy:r~stress etan:r=0~stress fail:r=1e21~1 tdel:r=0~time"),
                       optional_card("c:r=0~rate p:r=0~1 lcss:i=0@curve lcsr:i=0@curve vp:r=0~1 unused:r rfiltf:r=0~1"),
                       optional_card("eps1:r~1 eps2:r~1 eps3:r~1 eps4:r~1 eps5:r~1 eps6:r~1 eps7:r~1 eps8:r~1"),
                       optional_card(
                           "es1:r~stress es2:r~stress es3:r~stress es4:r~stress es5:r~stress es6:r~stress es7:r~stress es8:r~stress")},
                      -1, {"MAT_024"}));
  k.push_back(keyword("MAT_RIGID", {title_option()},
                      {card("mid:i@material ro:r~density e:r~stress pr:r~1 n:r=0 couple:r=0 m:r=0 alias:a"),
                       optional_card("cmo:r=0 con1:r=0 con2:r=0"),
                       optional_card("lco_or_a1:r=0 a2:r=0 a3:r=0 v1:r=0 v2:r=0 v3:r=0")},
                      -1, {"MAT_020"}));

  k.push_back(keyword("SET_NODE_LIST", {title_option()},
                      {card("sid:i@set da1:r=0 da2:r=0 da3:r=0 da4:r=0 solver:a=MECH its:i=1"), id_list("nid", "node")}, 1));
  k.push_back(keyword("SET_PART_LIST", {title_option()},
                      {card("sid:i@set da1:r=0 da2:r=0 da3:r=0 da4:r=0 solver:a=MECH"), id_list("pid", "part")}, 1));
  k.push_back(keyword("SET_SHELL_LIST", {title_option()},
                      {card("sid:i@set da1:r=0 da2:r=0 da3:r=0 da4:r=0"), id_list("eid", "element")}, 1));
  k.push_back(keyword("SET_SOLID", {title_option()}, {card("sid:i@set solver:a=MECH"), id_list("k", "element")}, 1));

  k.push_back(keyword("BOUNDARY_PRESCRIBED_MOTION_NODE", {id_option()}, prescribed_motion_cards("nid:i@node"), 0));
  k.push_back(keyword("BOUNDARY_PRESCRIBED_MOTION_SET", {id_option()}, prescribed_motion_cards("nsid:i@set"), 0));
  k.push_back(keyword("BOUNDARY_PRESCRIBED_MOTION_RIGID", {id_option()}, prescribed_motion_cards("pid:i@part"), 0));
  const char* spc_dofs = " cid:i=0@define dofx:i=0 dofy:i=0 dofz:i=0 dofrx:i=0 dofry:i=0 dofrz:i=0";
  k.push_back(keyword("BOUNDARY_SPC_NODE", {id_option()}, {card(std::string("nid:i@node") + spc_dofs)}, 0));
  k.push_back(keyword("BOUNDARY_SPC_SET", {id_option()}, {card(std::string("nsid:i@set") + spc_dofs)}, 0));

  const char* velocity_fields =
      "vx:r=0~velocity^ vy:r=0~velocity^ vz:r=0~velocity^ vxr:r=0~rate^ vyr:r=0~rate^ vzr:r=0~rate^";
  k.push_back(keyword("INITIAL_VELOCITY", {},
                      {card("nsid:i@set nsidex:i=0@set boxid:i=0@define irigid:i=0 icid:i=0@define"),
                       card(velocity_fields),
                       conditional_card("vxe:r=0~velocity^ vye:r=0~velocity^ vze:r=0~velocity^ vxre:r=0~rate^ vyre:r=0~rate^ "
                                        "vzre:r=0~rate^",
                                        [](std::span<const CardRecord> g) { return g.front().integer("nsidex") > 0; })}));
  k.push_back(keyword("INITIAL_VELOCITY_NODE", {},
                      {card(std::string("nid:i@node ") + velocity_fields + " icid:i=0@define")}, 0));
  k.push_back(keyword("INITIAL_VELOCITY_GENERATION", {},
                      {card("id:i@by_type styp:i omega:r=0~rate vx:r=0~velocity^ vy:r=0~velocity^ vz:r=0~velocity^ ivatn:i=0 "
                            "icid:i=0@define"),
                       card("xc:r=0~length^ yc:r=0~length^ zc:r=0~length^ nx:r=0~1^ ny:r=0~1^ nz:r=0~1^ phase:i=0 irigid:i=0")},
                      0));

  k.push_back(keyword("DEFINE_CURVE", {title_option()},
                      {card("lcid:i@curve sidr:i=0 sfa:r=1.0 sfo:r=1.0 offa:r=0 offo:r=0 dattyp:i=0 lcint:i=0"),
                       card("a1:r20=0 o1:r20=0")},
                      1));

  // *DEFINE_TRANSFORMATION: the id, then one card per step (TRANSL, SCALE, ROTATE, POINT, ...),
  // applied in order; what A1-A7 mean depends on the option (define_transformation.cpp).
  k.push_back(keyword("DEFINE_TRANSFORMATION", {title_option()},
                      {card("tranid:i@define"), card("option:a a1:r a2:r a3:r a4:r a5:r a6:r a7:r")}, 1));
  // *INCLUDE_TRANSFORM: a file read with id offsets, unit factors and a transformation. The file
  // name (card 1) may be longer than its 80 columns: the reader takes it from the line itself.
  k.push_back(keyword("INCLUDE_TRANSFORM", {},
                      {card("filename:a80"),
                       optional_card("idnoff:i=0 ideoff:i=0 idpoff:i=0 idmoff:i=0 idsoff:i=0 idfoff:i=0 iddoff:i=0"),
                       optional_card("idroff:i=0 unused:a prefix:a suffix:a"),
                       optional_card("fctmas:r=1 fcttim:r=1 fctlen:r=1 fcttem:a incout1:i=0 fctchg:r=1"),
                       optional_card("tranid:i=0")}));

  k.push_back(keyword("CONSTRAINED_EXTRA_NODES_SET", {}, {card("pid:i@part nsid:i@set iflag:i=0")}, 0));
  k.push_back(keyword("CONSTRAINED_EXTRA_NODES_NODE", {}, {card("pid:i@part nid:i@node iflag:i=0")}, 0));
  k.push_back(keyword("CONSTRAINED_NODAL_RIGID_BODY", {title_option()},
                      {card("pid:i@part cid:i=0@define nsid:i@set pnode:i=0@node iprt:i=0 drflag:i=0 rrflag:i=0")}, 0));

  k.push_back(keyword("CONTROL_TERMINATION", {},
                      {card("endtim:r=0~time endcyc:i=0 dtmin:r=0~1 endeng:r=0~1 endmas:r=1e8~1 nosol:i=0")}));
  k.push_back(keyword("CONTROL_TIMESTEP", {},
                      {card("dtinit:r=0~time tssfac:r=0.9~1 isdo:i=0 tslimt:r=0~time dt2ms:r=0~time lctm:i=0@curve erode:i=0 ms1st:i=0"),
                       optional_card("dt2msf:r~1 dt2mslc:i@curve imscl:i@set unused1:i unused2:i rmscl:r=0~1 emscl:r=0~1 ihdo:i=0"),
                       optional_card("rmavg:r igado:i=0 dtusr:r dtdynv:i")}));
  k.push_back(keyword("CONTROL_HOURGLASS", {}, {card("ihq:i=1 qh:r=0.1~1")}));
  k.push_back(keyword("CONTROL_BULK_VISCOSITY", {}, {card("q1:r=1.5~1 q2:r=0.06~1 type:i=1 btype:i=0 tstype:i=0")}));
  k.push_back(keyword(
      "CONTROL_SHELL", {},
      {card("wrpang:r=20 esort:i=0 irnxx:i=-1 istupd:i=0 theory:i=2 bwc:i=2 miter:i=1 proj:i=0"),
       optional_card("rotascl:r=1 intgrd:i=0 lamsht:i=0 cstyp6:i=1 thshel:i=0"),
       optional_card("pstupd:i=0 sidt4tu:i=0 cntco:i=0 itsflg:i=0 irquad:i=3 w_mode:r stretch:r icrq:i=0"),
       optional_card("nfail1:i nfail4:i psnfail:i=0 keepcs:i=0 delfr:i=0 drcpsid:i=0 drcprm:r=1 intperr:i=0"),
       optional_card("drcmth:i=0 lispsid:i=0 nlocdt:i=0 iswshl:i=0")}));
  k.push_back(keyword("HOURGLASS", {title_option()},
                      {card("hgid:i@other ihq:i=0 qm:r=0.1~1 ibq:i q1:r=1.5~1 q2:r=0.06~1 qb:r=0.1~1 qw:r=0.1~1")}));

  // The automatic contacts share their cards (the single surface's MSID and MSTYP unused).
  auto contact_cards = [] {
    return std::vector{card("ssid:i=0@by_type msid:i=0@by_type sstyp:i=0 mstyp:i=0 sboxid:i=0@define mboxid:i=0@define spr:i=0 mpr:i=0"),
       card("fs:r=0~1 fd:r=0~1 dc:r=0 vc:r=0~stress vdc:r=0~1 penchk:i=0 bt:r=0~time dt:r=1e20~time"),
       card("sfs:r=1~1 sfm:r=1~1 sst:r~length mst:r~length sfst:r=1~1 sfmt:r=1~1 fsf:r=1~1 vsf:r=1~1"),
       optional_card("soft:i=0 sofscl:r=0.1~1 lcidab:i=0@curve maxpar:r=1.025 sbopt:i=2 depth:i=2 bsort:i frcfrq:i=1"),
       optional_card("penmax:r=0 thkopt:i=0 shlthk:i=0 snlog:i=0 isym:i=0 i2d3d:i=0 sldthk:r=0 sldstf:r=0"),
       optional_card("igap:i=1 ignore:i=0 dprfac:r=0 dtstif:r=0 edgek:r=0 unused:r flangl:r=0 cid_rcf:i=0"),
       optional_card("q2tri:i=0 dtpchk:r=0 sfnbr:r=0 fnlscl:r=0 dnlscl:r=0 tcso:i=0 tiedid:i=0 shledg:i=0")};
  };
  k.push_back(keyword("CONTACT_AUTOMATIC_SINGLE_SURFACE", {id_option()}, contact_cards()));
  k.push_back(keyword("CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", {id_option()}, contact_cards()));

  // The project's two-scale keywords (LS-DYNA has none for this; docs/keywords.md documents
  // every field): meso domains, their immersed coupling to shells, and the subcycling control.
  k.push_back(keyword("TWOSCALE_MESO_DOMAIN", {title_option()}, {card("did:i@other psid:i@set tssfm:r=0~1 rank:i=0")}));
  k.push_back(keyword("TWOSCALE_COUPLING_SHELL", {title_option()},
                      {card("cid:i@other did:i@other ssid:i@set nsid:i=0@set tol:r=0~length irot:i=1 ithk:i=1"),
                       optional_card("start:r=0~time end:r=1e20~time")}));
  k.push_back(keyword("CONTROL_TWOSCALE", {}, {card("tssfm:r=0~1 nsmax:i=1000 nsfix:i=0 dist:i=0 msfac:r=0~1 msmax:r=0.05~1")}));
  k.push_back(keyword("TWOSCALE_FASTENER_CONTACT", {title_option()},
                      {card("pid:i@part nsid:i@set fric:r=0.2~1 sfs:r=1~1 preload:r=0~force tpre:r=0~time"),
                       card("xc:r=0~length^ yc:r=0~length^ zc:r=0~length^ ax:r=0~1^ ay:r=0~1^ az:r=1~1^"),
                       card("rs:r~length zs1:r~length zs2:r~length rh:r=0~length zh:r=0~length rn:r=0~length zn:r=0~length re:r=0~length")}));

  k.push_back(keyword("DATABASE_BINARY_D3PLOT", {},
                      {card("dt:r=0~time lcdt:i=0@curve beam:i=0 npltc:i=0 psetid:i=0@set"),
                       optional_card("ioopt:i=0 rate:r cutoff:r window:r type:i=0 pset:i=0")}));
  k.push_back(keyword("DATABASE_GLSTAT", {}, database_ascii_cards()));
  k.push_back(keyword("DATABASE_BNDOUT", {}, database_ascii_cards()));
  k.push_back(keyword("DATABASE_NODOUT", {}, {card("dt:r=0~time binary:i=0 lcur:i=0@curve ioopt:i=1 dthf:r=0~time binhf:i=0")}));
  k.push_back(keyword("DATABASE_HISTORY_NODE", {}, {id_list("id", "node")}, 0));
  k.push_back(keyword("DATABASE_HISTORY_NODE_SET", {}, {id_list("id", "set")}, 0));
  return k;
}

}  // namespace

const SchemaRegistry& SchemaRegistry::builtin() {
  static const SchemaRegistry registry(builtin_schemas());
  return registry;
}

}  // namespace keyword
