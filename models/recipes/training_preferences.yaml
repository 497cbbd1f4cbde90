# The shipped TTP checkpoint's training preferences: the first 200 of
# ttp_drake.task.preferences.training_pool() (the paper's seven first). None of
# preferences.unseen_test() is among them.
- name: top-Tcgs-BPptb
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
- name: bottom-Tcgs-BPptb
  first_rack: bottom
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
- name: bottom-Tpgc-BbtPs
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_bowl
- name: bottom-Tspcg-BtPb
  first_rack: bottom
  top:
  - small_bowl
  - small_plate
  - cup
  - glass
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tcsg-BbPpt
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: top-Tgcs-BtPbp
  first_rack: top
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - tray
  - big_plate
  - big_bowl
  - small_plate
- name: bottom-Tgcs-BtpPb
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - tray
  - small_plate
  - big_plate
  - big_bowl
- name: bottom-Tgcp-BbstP
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - big_bowl
  - small_bowl
  - tray
  - big_plate
- name: top-Tgc-BpbPts
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - big_bowl
  - big_plate
  - tray
  - small_bowl
- name: top-Tgsc-BptbP
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - small_plate
  - tray
  - big_bowl
  - big_plate
- name: top-Tscpg-BtbP
  first_rack: top
  top:
  - small_bowl
  - cup
  - small_plate
  - glass
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tcg-BpPtbs
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_plate
  - tray
  - big_bowl
  - small_bowl
- name: top-Tscg-BPptb
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
- name: top-Tgc-BsbpPt
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_bowl
  - small_plate
  - big_plate
  - tray
- name: top-Tcg-BbptsP
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - small_plate
  - tray
  - small_bowl
  - big_plate
- name: top-Tcg-BPstpb
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - small_bowl
  - tray
  - small_plate
  - big_bowl
- name: bottom-Tcspg-BtbP
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - small_plate
  - glass
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tgpc-BbPst
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - tray
- name: bottom-Tgc-BpPstb
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - big_plate
  - small_bowl
  - tray
  - big_bowl
- name: top-Tpscg-BtPb
  first_rack: top
  top:
  - small_plate
  - small_bowl
  - cup
  - glass
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tcgs-BPtbp
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - big_plate
  - tray
  - big_bowl
  - small_plate
- name: top-Tcg-BPbpst
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - small_bowl
  - tray
- name: top-Tcg-BtbspP
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - tray
  - big_bowl
  - small_bowl
  - small_plate
  - big_plate
- name: bottom-Tpcg-BPbst
  first_rack: bottom
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_plate
  - big_bowl
  - small_bowl
  - tray
- name: bottom-Tcsg-BptPb
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - small_plate
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tcgsp-BbtP
  first_rack: bottom
  top:
  - cup
  - glass
  - small_bowl
  - small_plate
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tgpc-BsbtP
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - small_bowl
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tpcsg-BPbt
  first_rack: bottom
  top:
  - small_plate
  - cup
  - small_bowl
  - glass
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: top-Tgpc-BtbPs
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_bowl
- name: top-Tscg-BPbtp
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_plate
- name: bottom-Tgcs-BbPpt
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: top-Tpgsc-BbtP
  first_rack: top
  top:
  - small_plate
  - glass
  - small_bowl
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tcpg-BsPtb
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - small_bowl
  - big_plate
  - tray
  - big_bowl
- name: top-Tgc-BPtpbs
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - tray
  - small_plate
  - big_bowl
  - small_bowl
- name: top-Tgc-BsPbpt
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - small_plate
  - tray
- name: top-Tcg-BspbPt
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - small_plate
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tsgc-BbtPp
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_plate
- name: bottom-Tgcs-BpbtP
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - small_plate
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tcsg-BtpPb
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - tray
  - small_plate
  - big_plate
  - big_bowl
- name: bottom-Tgpc-BbtPs
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_bowl
- name: bottom-Tpgc-BsPtb
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - small_bowl
  - big_plate
  - tray
  - big_bowl
- name: top-Tcgs-BPtpb
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - big_plate
  - tray
  - small_plate
  - big_bowl
- name: bottom-Tgc-BbstpP
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - small_bowl
  - tray
  - small_plate
  - big_plate
- name: bottom-Tcpsg-BbPt
  first_rack: bottom
  top:
  - cup
  - small_plate
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tgc-BtpbsP
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - tray
  - small_plate
  - big_bowl
  - small_bowl
  - big_plate
- name: top-Tgc-BptPbs
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - tray
  - big_plate
  - big_bowl
  - small_bowl
- name: bottom-Tgcs-BpPbt
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - small_plate
  - big_plate
  - big_bowl
  - tray
- name: top-Tcsg-BtPpb
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - tray
  - big_plate
  - small_plate
  - big_bowl
- name: bottom-Tgcsp-BbPt
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  - small_plate
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: top-Tgspc-BPtb
  first_rack: top
  top:
  - glass
  - small_bowl
  - small_plate
  - cup
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tgcsp-BbtP
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  - small_plate
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tspcg-BtbP
  first_rack: bottom
  top:
  - small_bowl
  - small_plate
  - cup
  - glass
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tgcsp-BPbt
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  - small_plate
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: top-Tpsgc-BtbP
  first_rack: top
  top:
  - small_plate
  - small_bowl
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tcgsp-BtPb
  first_rack: bottom
  top:
  - cup
  - glass
  - small_bowl
  - small_plate
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tgc-BPsbpt
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - small_bowl
  - big_bowl
  - small_plate
  - tray
- name: top-Tcgs-BtbpP
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - tray
  - big_bowl
  - small_plate
  - big_plate
- name: bottom-Tgpsc-BtPb
  first_rack: bottom
  top:
  - glass
  - small_plate
  - small_bowl
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tspcg-BbtP
  first_rack: bottom
  top:
  - small_bowl
  - small_plate
  - cup
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tgc-BPsbtp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - small_bowl
  - big_bowl
  - tray
  - small_plate
- name: bottom-Tgsc-BbpPt
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - big_bowl
  - small_plate
  - big_plate
  - tray
- name: top-Tpcg-BPsbt
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_plate
  - small_bowl
  - big_bowl
  - tray
- name: bottom-Tcpg-BsbtP
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - small_bowl
  - big_bowl
  - tray
  - big_plate
- name: top-Tgpc-BstbP
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - small_bowl
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tcg-BPbspt
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - big_bowl
  - small_bowl
  - small_plate
  - tray
- name: top-Tsgc-BPbpt
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - tray
- name: bottom-Tcgp-BPbst
  first_rack: bottom
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - big_plate
  - big_bowl
  - small_bowl
  - tray
- name: bottom-Tcgps-BtbP
  first_rack: bottom
  top:
  - cup
  - glass
  - small_plate
  - small_bowl
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tcpg-BstbP
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - small_bowl
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tpgc-BPtsb
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - big_plate
  - tray
  - small_bowl
  - big_bowl
- name: bottom-Tpgc-BbsPt
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - tray
- name: top-Tgcsp-BPtb
  first_rack: top
  top:
  - glass
  - cup
  - small_bowl
  - small_plate
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tgsc-BPbtp
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_plate
- name: top-Tcsg-BPbtp
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_plate
- name: top-Tcpsg-BPtb
  first_rack: top
  top:
  - cup
  - small_plate
  - small_bowl
  - glass
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tgcs-BptbP
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - small_plate
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tgc-BsbpPt
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_bowl
  - small_plate
  - big_plate
  - tray
- name: bottom-Tgc-BbPtsp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_bowl
  - small_plate
- name: bottom-Tcsg-BpPtb
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - small_plate
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tcg-BsPtbp
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - big_plate
  - tray
  - big_bowl
  - small_plate
- name: top-Tcpg-BsbtP
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - small_bowl
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tgc-BtpsPb
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - tray
  - small_plate
  - small_bowl
  - big_plate
  - big_bowl
- name: bottom-Tcsg-BbtPp
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_plate
- name: top-Tcg-BbspPt
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - small_bowl
  - small_plate
  - big_plate
  - tray
- name: bottom-Tpcg-BbPst
  first_rack: bottom
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - tray
- name: top-Tgcp-BtsPb
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - tray
  - small_bowl
  - big_plate
  - big_bowl
- name: top-Tpgc-BsPbt
  first_rack: top
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tcg-BpbtPs
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_bowl
  - tray
  - big_plate
  - small_bowl
- name: top-Tgc-BpbtsP
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - big_bowl
  - tray
  - small_bowl
  - big_plate
- name: bottom-Tcg-BstpbP
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - tray
  - small_plate
  - big_bowl
  - big_plate
- name: bottom-Tpsgc-BtbP
  first_rack: bottom
  top:
  - small_plate
  - small_bowl
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tpgc-BbtsP
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - big_bowl
  - tray
  - small_bowl
  - big_plate
- name: bottom-Tcg-BtbPps
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_plate
  - small_bowl
- name: top-Tcgsp-BbtP
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  - small_plate
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tgc-BbpPst
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - small_plate
  - big_plate
  - small_bowl
  - tray
- name: bottom-Tcg-BbsPpt
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - small_plate
  - tray
- name: bottom-Tgc-BptbsP
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - tray
  - big_bowl
  - small_bowl
  - big_plate
- name: bottom-Tpcg-BbPts
  first_rack: bottom
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_bowl
- name: bottom-Tgcp-BPstb
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - big_plate
  - small_bowl
  - tray
  - big_bowl
- name: top-Tpscg-BbPt
  first_rack: top
  top:
  - small_plate
  - small_bowl
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: top-Tgc-BPpstb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - small_plate
  - small_bowl
  - tray
  - big_bowl
- name: top-Tcgs-BptPb
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - small_plate
  - tray
  - big_plate
  - big_bowl
- name: top-Tgc-BtsPpb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - tray
  - small_bowl
  - big_plate
  - small_plate
  - big_bowl
- name: top-Tgc-BbPtsp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_bowl
  - small_plate
- name: bottom-Tgc-BPpstb
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - small_plate
  - small_bowl
  - tray
  - big_bowl
- name: top-Tpcg-BtbsP
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - tray
  - big_bowl
  - small_bowl
  - big_plate
- name: bottom-Tscgp-BPtb
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  - small_plate
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tcpgs-BPtb
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  - small_bowl
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: top-Tgc-BsPtbp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_plate
  - tray
  - big_bowl
  - small_plate
- name: top-Tcg-BpPstb
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_plate
  - small_bowl
  - tray
  - big_bowl
- name: bottom-Tgc-BspPtb
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - small_plate
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tcg-BPptbs
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
  - small_bowl
- name: bottom-Tgpc-BPbts
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_bowl
- name: top-Tgc-BpstPb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - small_bowl
  - tray
  - big_plate
  - big_bowl
- name: top-Tgc-BpsPtb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - small_bowl
  - big_plate
  - tray
  - big_bowl
- name: top-Tgc-BpstbP
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - small_bowl
  - tray
  - big_bowl
  - big_plate
- name: top-Tgc-BsptbP
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - small_plate
  - tray
  - big_bowl
  - big_plate
- name: top-Tpgc-BtPbs
  first_rack: top
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
  - small_bowl
- name: bottom-Tsgc-BpbtP
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - small_plate
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tpscg-BPtb
  first_rack: bottom
  top:
  - small_plate
  - small_bowl
  - cup
  - glass
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tsgc-BtpPb
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - tray
  - small_plate
  - big_plate
  - big_bowl
- name: top-Tcgsp-BPbt
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  - small_plate
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: top-Tscg-BbptP
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_bowl
  - small_plate
  - tray
  - big_plate
- name: bottom-Tcg-BPbpst
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - small_bowl
  - tray
- name: top-Tgsc-BPbtp
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_plate
- name: top-Tcsgp-BbtP
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  - small_plate
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tcgp-BstPb
  first_rack: top
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - small_bowl
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tgc-BptPbs
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - tray
  - big_plate
  - big_bowl
  - small_bowl
- name: bottom-Tscgp-BbPt
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  - small_plate
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tpgc-BtPbs
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
  - small_bowl
- name: bottom-Tgc-BPtpsb
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - tray
  - small_plate
  - small_bowl
  - big_bowl
- name: top-Tcg-BbPtps
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_plate
  - small_bowl
- name: bottom-Tgc-BpPbts
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - big_plate
  - big_bowl
  - tray
  - small_bowl
- name: bottom-Tcgs-BtbpP
  first_rack: bottom
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - tray
  - big_bowl
  - small_plate
  - big_plate
- name: top-Tgc-BtPspb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - tray
  - big_plate
  - small_bowl
  - small_plate
  - big_bowl
- name: bottom-Tcpgs-BtPb
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  - small_bowl
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tscpg-BbtP
  first_rack: top
  top:
  - small_bowl
  - cup
  - small_plate
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tgc-BPstpb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - small_bowl
  - tray
  - small_plate
  - big_bowl
- name: bottom-Tpcsg-BbtP
  first_rack: bottom
  top:
  - small_plate
  - cup
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tsgcp-BtPb
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  - small_plate
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tcgp-BbstP
  first_rack: top
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - big_bowl
  - small_bowl
  - tray
  - big_plate
- name: bottom-Tcg-BstPpb
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - tray
  - big_plate
  - small_plate
  - big_bowl
- name: bottom-Tscpg-BbPt
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - small_plate
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tgc-BPbpst
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - small_bowl
  - tray
- name: bottom-Tcg-BbPtsp
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_bowl
  - small_plate
- name: top-Tcg-BbPspt
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - small_plate
  - tray
- name: top-Tpgcs-BPbt
  first_rack: top
  top:
  - small_plate
  - glass
  - cup
  - small_bowl
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: top-Tcg-BtsPbp
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - tray
  - small_bowl
  - big_plate
  - big_bowl
  - small_plate
- name: bottom-Tcg-BpsbPt
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - small_bowl
  - big_bowl
  - big_plate
  - tray
- name: top-Tcpg-BstbP
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - small_bowl
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tcg-BstbpP
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - tray
  - big_bowl
  - small_plate
  - big_plate
- name: top-Tgc-BpbstP
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - big_bowl
  - small_bowl
  - tray
  - big_plate
- name: top-Tcpsg-BPbt
  first_rack: top
  top:
  - cup
  - small_plate
  - small_bowl
  - glass
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: top-Tcg-BbsPpt
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - small_plate
  - tray
- name: bottom-Tcpg-BbPst
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - tray
- name: top-Tcgs-BpPbt
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - small_plate
  - big_plate
  - big_bowl
  - tray
- name: top-Tcg-BpPsbt
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_plate
  - small_bowl
  - big_bowl
  - tray
- name: top-Tgsc-BtbPp
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_plate
- name: top-Tcg-BptsPb
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - tray
  - small_bowl
  - big_plate
  - big_bowl
- name: top-Tcsg-BbtPp
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_plate
- name: bottom-Tcg-BsbPpt
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: bottom-Tcg-BtbPsp
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_bowl
  - small_plate
- name: bottom-Tspgc-BtPb
  first_rack: bottom
  top:
  - small_bowl
  - small_plate
  - glass
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tcg-BpPtbs
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_plate
  - tray
  - big_bowl
  - small_bowl
- name: top-Tgc-BstpbP
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - tray
  - small_plate
  - big_bowl
  - big_plate
- name: top-Tpgc-BbstP
  first_rack: top
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - big_bowl
  - small_bowl
  - tray
  - big_plate
- name: top-Tpcg-BbsPt
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - tray
- name: top-Tgpc-BbtPs
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_bowl
- name: top-Tscpg-BtPb
  first_rack: top
  top:
  - small_bowl
  - cup
  - small_plate
  - glass
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tgc-BbPstp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - tray
  - small_plate
- name: bottom-Tpcg-BbtPs
  first_rack: bottom
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_bowl
- name: bottom-Tcpsg-BtbP
  first_rack: bottom
  top:
  - cup
  - small_plate
  - small_bowl
  - glass
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tpgc-BsbtP
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - small_bowl
  - big_bowl
  - tray
  - big_plate
- name: top-Tgcp-BbPst
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - tray
- name: bottom-Tpgc-BbPst
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - tray
- name: top-Tscgp-BtbP
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  - small_plate
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tscgp-BtPb
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  - small_plate
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tcpg-BsPtb
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - small_bowl
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tcspg-BtPb
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - small_plate
  - glass
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tcpg-BtsPb
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - tray
  - small_bowl
  - big_plate
  - big_bowl
- name: bottom-Tsgc-BbPpt
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: top-Tpgsc-BPtb
  first_rack: top
  top:
  - small_plate
  - glass
  - small_bowl
  - cup
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tscg-BpbtP
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - small_plate
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tcsg-BbtpP
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - tray
  - small_plate
  - big_plate
- name: bottom-Tpcg-BtsbP
  first_rack: bottom
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - tray
  - small_bowl
  - big_bowl
  - big_plate
- name: top-Tpcg-BsPbt
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
- name: top-Tpcgs-BbPt
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  - small_bowl
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: top-Tgc-BtpsPb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - tray
  - small_plate
  - small_bowl
  - big_plate
  - big_bowl
- name: top-Tgscp-BbtP
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  - small_plate
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tcg-BptsbP
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - tray
  - small_bowl
  - big_bowl
  - big_plate
- name: bottom-Tscpg-BbtP
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - small_plate
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tscg-BbtPp
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_plate
- name: top-Tpcgs-BtPb
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  - small_bowl
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tgc-BsPbtp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
  - small_plate
- name: bottom-Tgc-BpbtPs
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - big_bowl
  - tray
  - big_plate
  - small_bowl
- name: top-Tsgc-BtpbP
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - tray
  - small_plate
  - big_bowl
  - big_plate
- name: top-Tcpg-BsPbt
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tcg-BpsPtb
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - small_bowl
  - big_plate
  - tray
  - big_bowl
- name: top-Tgc-BptsPb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - tray
  - small_bowl
  - big_plate
  - big_bowl
- name: top-Tsgc-BtpPb
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - tray
  - small_plate
  - big_plate
  - big_bowl
