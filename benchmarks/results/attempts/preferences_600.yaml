# The first 600 of ttp_drake.task.preferences.training_pool() (the shipped model's 200 first):
# the training preferences of the attempts in this directory. None of preferences.unseen_test().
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
- name: top-Tpcsg-BPbt
  first_rack: top
  top:
  - small_plate
  - cup
  - small_bowl
  - glass
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tcg-BptsbP
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - tray
  - small_bowl
  - big_bowl
  - big_plate
- name: top-Tpcgs-BPtb
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  - small_bowl
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: top-Tgc-BtpPsb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - tray
  - small_plate
  - big_plate
  - small_bowl
  - big_bowl
- name: top-Tgpsc-BtPb
  first_rack: top
  top:
  - glass
  - small_plate
  - small_bowl
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tcg-BpPbst
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_plate
  - big_bowl
  - small_bowl
  - tray
- name: top-Tgcs-BtPpb
  first_rack: top
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - tray
  - big_plate
  - small_plate
  - big_bowl
- name: top-Tspcg-BtPb
  first_rack: top
  top:
  - small_bowl
  - small_plate
  - cup
  - glass
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tgc-BtbpsP
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - small_plate
  - small_bowl
  - big_plate
- name: top-Tcsg-BpbtP
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - small_plate
  - big_bowl
  - tray
  - big_plate
- name: top-Tcgs-BtPpb
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - tray
  - big_plate
  - small_plate
  - big_bowl
- name: bottom-Tcsg-BPbpt
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - tray
- name: bottom-Tcsg-BPptb
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
- name: bottom-Tcg-BbPstp
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - tray
  - small_plate
- name: bottom-Tgc-BsPpbt
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_plate
  - small_plate
  - big_bowl
  - tray
- name: bottom-Tcgp-BPsbt
  first_rack: bottom
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - big_plate
  - small_bowl
  - big_bowl
  - tray
- name: bottom-Tcg-BtspPb
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - tray
  - small_bowl
  - small_plate
  - big_plate
  - big_bowl
- name: bottom-Tgsc-BptPb
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - small_plate
  - tray
  - big_plate
  - big_bowl
- name: top-Tcg-BbpsPt
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - small_plate
  - small_bowl
  - big_plate
  - tray
- name: bottom-Tpgsc-BbPt
  first_rack: bottom
  top:
  - small_plate
  - glass
  - small_bowl
  - cup
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tgc-BbsPtp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - tray
  - small_plate
- name: bottom-Tcpsg-BPtb
  first_rack: bottom
  top:
  - cup
  - small_plate
  - small_bowl
  - glass
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tcg-BsbtPp
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - big_bowl
  - tray
  - big_plate
  - small_plate
- name: bottom-Tpgc-BPbts
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_bowl
- name: bottom-Tcsg-BtPbp
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - tray
  - big_plate
  - big_bowl
  - small_plate
- name: top-Tgsc-BbptP
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - big_bowl
  - small_plate
  - tray
  - big_plate
- name: bottom-Tsgcp-BtbP
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  - small_plate
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tcpsg-BtPb
  first_rack: bottom
  top:
  - cup
  - small_plate
  - small_bowl
  - glass
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tcpg-BPbst
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - big_plate
  - big_bowl
  - small_bowl
  - tray
- name: top-Tcgs-BbPtp
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_plate
- name: top-Tcspg-BbPt
  first_rack: top
  top:
  - cup
  - small_bowl
  - small_plate
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tcg-BtbpPs
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - tray
  - big_bowl
  - small_plate
  - big_plate
  - small_bowl
- name: bottom-Tgc-BPtbps
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - tray
  - big_bowl
  - small_plate
  - small_bowl
- name: top-Tgsc-BpPbt
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - small_plate
  - big_plate
  - big_bowl
  - tray
- name: top-Tcgp-BtPsb
  first_rack: top
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - tray
  - big_plate
  - small_bowl
  - big_bowl
- name: bottom-Tcsg-BtPpb
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - tray
  - big_plate
  - small_plate
  - big_bowl
- name: bottom-Tcg-BbptPs
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - small_plate
  - tray
  - big_plate
  - small_bowl
- name: top-Tcgs-BPpbt
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - big_plate
  - small_plate
  - big_bowl
  - tray
- name: top-Tcg-BsPtbp
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - big_plate
  - tray
  - big_bowl
  - small_plate
- name: bottom-Tpcsg-BbPt
  first_rack: bottom
  top:
  - small_plate
  - cup
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: top-Tcg-BPpbst
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - small_plate
  - big_bowl
  - small_bowl
  - tray
- name: top-Tcgs-BpbtP
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - small_plate
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tcsg-BtbpP
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - tray
  - big_bowl
  - small_plate
  - big_plate
- name: bottom-Tcg-BpbPst
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_bowl
  - big_plate
  - small_bowl
  - tray
- name: bottom-Tcgs-BpPtb
  first_rack: bottom
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - small_plate
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tsgpc-BtPb
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - small_plate
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tgc-BbstPp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - small_bowl
  - tray
  - big_plate
  - small_plate
- name: top-Tgsc-BtpPb
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - tray
  - small_plate
  - big_plate
  - big_bowl
- name: top-Tsgc-BpbtP
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - small_plate
  - big_bowl
  - tray
  - big_plate
- name: top-Tpgc-BtbPs
  first_rack: top
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_bowl
- name: bottom-Tgc-BpbtsP
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - big_bowl
  - tray
  - small_bowl
  - big_plate
- name: bottom-Tgc-BtpbPs
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - tray
  - small_plate
  - big_bowl
  - big_plate
  - small_bowl
- name: bottom-Tgc-BsbptP
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_bowl
  - small_plate
  - tray
  - big_plate
- name: top-Tsgc-BpbPt
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - small_plate
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tgc-BbsPpt
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - small_plate
  - tray
- name: bottom-Tgpcs-BtbP
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  - small_bowl
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: top-Tgpc-BsPbt
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
- name: top-Tgpcs-BbPt
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  - small_bowl
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: top-Tgsc-BbpPt
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - big_bowl
  - small_plate
  - big_plate
  - tray
- name: bottom-Tgc-BbptPs
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - small_plate
  - tray
  - big_plate
  - small_bowl
- name: bottom-Tgpc-BtsPb
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - tray
  - small_bowl
  - big_plate
  - big_bowl
- name: bottom-Tscg-BPbpt
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - tray
- name: top-Tsgc-BtPbp
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
  - small_plate
- name: top-Tgpsc-BtbP
  first_rack: top
  top:
  - glass
  - small_plate
  - small_bowl
  - cup
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: top-Tcg-BsPbtp
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
  - small_plate
- name: bottom-Tcsg-BtpbP
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - tray
  - small_plate
  - big_bowl
  - big_plate
- name: top-Tcg-BbPstp
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - tray
  - small_plate
- name: top-Tgcp-BstPb
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - small_bowl
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tgcps-BbtP
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  - small_bowl
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tscg-BtbpP
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - tray
  - big_bowl
  - small_plate
  - big_plate
- name: bottom-Tspcg-BbPt
  first_rack: bottom
  top:
  - small_bowl
  - small_plate
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: top-Tcg-BtpbPs
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - tray
  - small_plate
  - big_bowl
  - big_plate
  - small_bowl
- name: bottom-Tcspg-BPtb
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - small_plate
  - glass
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: top-Tscg-BbPtp
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_plate
- name: bottom-Tgc-BPstpb
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - small_bowl
  - tray
  - small_plate
  - big_bowl
- name: top-Tscg-BtpPb
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - tray
  - small_plate
  - big_plate
  - big_bowl
- name: bottom-Tcg-BstpPb
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - tray
  - small_plate
  - big_plate
  - big_bowl
- name: top-Tgpc-BPstb
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_plate
  - small_bowl
  - tray
  - big_bowl
- name: bottom-Tsgc-BbPtp
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_plate
- name: top-Tgpc-BbPst
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - tray
- name: top-Tgc-BbtpPs
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - tray
  - small_plate
  - big_plate
  - small_bowl
- name: bottom-Tgsc-BtPbp
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
  - small_plate
- name: bottom-Tcg-BtpPsb
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - tray
  - small_plate
  - big_plate
  - small_bowl
  - big_bowl
- name: bottom-Tgcp-BstbP
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - small_bowl
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tcg-BPtpsb
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - tray
  - small_plate
  - small_bowl
  - big_bowl
- name: bottom-Tpgsc-BbtP
  first_rack: bottom
  top:
  - small_plate
  - glass
  - small_bowl
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tcgps-BbtP
  first_rack: bottom
  top:
  - cup
  - glass
  - small_plate
  - small_bowl
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tscg-BbtpP
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_bowl
  - tray
  - small_plate
  - big_plate
- name: top-Tcgp-BsPbt
  first_rack: top
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
- name: top-Tpcg-BbtsP
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_bowl
  - tray
  - small_bowl
  - big_plate
- name: bottom-Tgcp-BtbsP
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - tray
  - big_bowl
  - small_bowl
  - big_plate
- name: top-Tgc-BptbsP
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - tray
  - big_bowl
  - small_bowl
  - big_plate
- name: bottom-Tgpc-BsPbt
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tgc-BsPbtp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
  - small_plate
- name: bottom-Tscg-BtPpb
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - tray
  - big_plate
  - small_plate
  - big_bowl
- name: top-Tgcsp-BbtP
  first_rack: top
  top:
  - glass
  - cup
  - small_bowl
  - small_plate
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tpcg-BPstb
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_plate
  - small_bowl
  - tray
  - big_bowl
- name: bottom-Tcg-BptPbs
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - tray
  - big_plate
  - big_bowl
  - small_bowl
- name: bottom-Tcsg-BbPpt
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: top-Tcsg-BpbPt
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - small_plate
  - big_bowl
  - big_plate
  - tray
- name: top-Tcpg-BPbst
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - big_plate
  - big_bowl
  - small_bowl
  - tray
- name: bottom-Tpgc-BsPbt
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
- name: top-Tcpg-BPbts
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_bowl
- name: top-Tgcsp-BtbP
  first_rack: top
  top:
  - glass
  - cup
  - small_bowl
  - small_plate
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: top-Tcg-BPptbs
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
  - small_bowl
- name: bottom-Tgpc-BbPts
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_bowl
- name: top-Tsgc-BptbP
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - small_plate
  - tray
  - big_bowl
  - big_plate
- name: top-Tcpsg-BbPt
  first_rack: top
  top:
  - cup
  - small_plate
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: top-Tgc-BpPtbs
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - big_plate
  - tray
  - big_bowl
  - small_bowl
- name: top-Tgc-BbsPpt
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - small_plate
  - tray
- name: bottom-Tcgp-BbsPt
  first_rack: bottom
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - tray
- name: top-Tgscp-BbPt
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  - small_plate
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tscg-BbtPp
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_plate
- name: bottom-Tgpc-BtsbP
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - tray
  - small_bowl
  - big_bowl
  - big_plate
- name: bottom-Tgc-BptPsb
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - tray
  - big_plate
  - small_bowl
  - big_bowl
- name: bottom-Tcg-BsPbpt
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - small_plate
  - tray
- name: top-Tpcsg-BbtP
  first_rack: top
  top:
  - small_plate
  - cup
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tpsgc-BbPt
  first_rack: bottom
  top:
  - small_plate
  - small_bowl
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tcpg-BsPbt
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
- name: top-Tgc-BtbPsp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_bowl
  - small_plate
- name: bottom-Tgc-BbtpsP
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - tray
  - small_plate
  - small_bowl
  - big_plate
- name: bottom-Tcg-BtPsbp
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - tray
  - big_plate
  - small_bowl
  - big_bowl
  - small_plate
- name: top-Tgc-BpPstb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - big_plate
  - small_bowl
  - tray
  - big_bowl
- name: bottom-Tcg-BbtsPp
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - tray
  - small_bowl
  - big_plate
  - small_plate
- name: bottom-Tgpsc-BPtb
  first_rack: bottom
  top:
  - glass
  - small_plate
  - small_bowl
  - cup
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tgc-BPbtps
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_plate
  - small_bowl
- name: top-Tcgps-BPbt
  first_rack: top
  top:
  - cup
  - glass
  - small_plate
  - small_bowl
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tgspc-BtPb
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - small_plate
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tpcgs-BtbP
  first_rack: bottom
  top:
  - small_plate
  - cup
  - glass
  - small_bowl
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: top-Tgcs-BPbpt
  first_rack: top
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - tray
- name: top-Tgc-BsPpbt
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_plate
  - small_plate
  - big_bowl
  - tray
- name: bottom-Tgcs-BbpPt
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - big_bowl
  - small_plate
  - big_plate
  - tray
- name: top-Tcg-BspPtb
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - small_plate
  - big_plate
  - tray
  - big_bowl
- name: top-Tpcg-BbtPs
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_bowl
- name: bottom-Tgsc-BpPbt
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - small_plate
  - big_plate
  - big_bowl
  - tray
- name: top-Tpcsg-BtPb
  first_rack: top
  top:
  - small_plate
  - cup
  - small_bowl
  - glass
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tgc-BbPpts
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - tray
  - small_bowl
- name: top-Tgsc-BPpbt
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - big_plate
  - small_plate
  - big_bowl
  - tray
- name: bottom-Tscg-BPptb
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
- name: bottom-Tcpg-BstPb
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - small_bowl
  - tray
  - big_plate
  - big_bowl
- name: top-Tpcg-BtbPs
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_bowl
- name: top-Tgc-BsPtpb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_plate
  - tray
  - small_plate
  - big_bowl
- name: top-Tscg-BpPbt
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - small_plate
  - big_plate
  - big_bowl
  - tray
- name: top-Tgcs-BbPtp
  first_rack: top
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_plate
- name: top-Tgcs-BbPpt
  first_rack: top
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: top-Tcsg-BPtpb
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_plate
  - tray
  - small_plate
  - big_bowl
- name: top-Tgpc-BPsbt
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_plate
  - small_bowl
  - big_bowl
  - tray
- name: top-Tcpsg-BbtP
  first_rack: top
  top:
  - cup
  - small_plate
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tcgp-BtsbP
  first_rack: bottom
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - tray
  - small_bowl
  - big_bowl
  - big_plate
- name: top-Tgc-BbstpP
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - small_bowl
  - tray
  - small_plate
  - big_plate
- name: top-Tcg-BtpPsb
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - tray
  - small_plate
  - big_plate
  - small_bowl
  - big_bowl
- name: top-Tscg-BtbpP
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - tray
  - big_bowl
  - small_plate
  - big_plate
- name: top-Tscg-BbPpt
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: bottom-Tsgcp-BbtP
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  - small_plate
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tcgs-BPtpb
  first_rack: bottom
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - big_plate
  - tray
  - small_plate
  - big_bowl
- name: bottom-Tgcp-BPsbt
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - big_plate
  - small_bowl
  - big_bowl
  - tray
- name: top-Tcg-BpbPts
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_bowl
  - big_plate
  - tray
  - small_bowl
- name: bottom-Tpgsc-BtbP
  first_rack: bottom
  top:
  - small_plate
  - glass
  - small_bowl
  - cup
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: top-Tcg-BstpPb
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - tray
  - small_plate
  - big_plate
  - big_bowl
- name: bottom-Tgcs-BPtpb
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - big_plate
  - tray
  - small_plate
  - big_bowl
- name: top-Tcsgp-BtPb
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  - small_plate
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tgcsp-BPtb
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  - small_plate
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tcgs-BPbpt
  first_rack: bottom
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - tray
- name: bottom-Tgpc-BsbPt
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - small_bowl
  - big_bowl
  - big_plate
  - tray
- name: top-Tgc-BpsbPt
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - small_bowl
  - big_bowl
  - big_plate
  - tray
- name: top-Tcg-BbtspP
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - tray
  - small_bowl
  - small_plate
  - big_plate
- name: bottom-Tcg-BtsPpb
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - tray
  - small_bowl
  - big_plate
  - small_plate
  - big_bowl
- name: bottom-Tscgp-BbtP
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  - small_plate
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tgc-BpsbPt
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - small_bowl
  - big_bowl
  - big_plate
  - tray
- name: top-Tsgpc-BPtb
  first_rack: top
  top:
  - small_bowl
  - glass
  - small_plate
  - cup
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: top-Tsgcp-BbPt
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  - small_plate
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: top-Tcg-BstPbp
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - tray
  - big_plate
  - big_bowl
  - small_plate
- name: top-Tgc-BbPtps
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_plate
  - small_bowl
- name: top-Tcsg-BpPbt
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - small_plate
  - big_plate
  - big_bowl
  - tray
- name: top-Tgcp-BtbsP
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - tray
  - big_bowl
  - small_bowl
  - big_plate
- name: top-Tgcps-BbtP
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  - small_bowl
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tcgp-BtsPb
  first_rack: top
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - tray
  - small_bowl
  - big_plate
  - big_bowl
- name: top-Tgc-BsbPpt
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: top-Tcg-BptPbs
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - tray
  - big_plate
  - big_bowl
  - small_bowl
- name: top-Tgsc-BbPtp
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_plate
- name: top-Tgc-BPbspt
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - small_bowl
  - small_plate
  - tray
- name: top-Tgc-BbtPps
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_plate
  - small_bowl
- name: top-Tcgsp-BbPt
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  - small_plate
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: top-Tgspc-BbtP
  first_rack: top
  top:
  - glass
  - small_bowl
  - small_plate
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tcpg-BPsbt
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - big_plate
  - small_bowl
  - big_bowl
  - tray
- name: top-Tgc-BPbpst
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - small_bowl
  - tray
- name: top-Tpsgc-BbtP
  first_rack: top
  top:
  - small_plate
  - small_bowl
  - glass
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tgcp-BtPsb
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - tray
  - big_plate
  - small_bowl
  - big_bowl
- name: top-Tgc-BsbtPp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_bowl
  - tray
  - big_plate
  - small_plate
- name: bottom-Tcg-BbPspt
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - small_plate
  - tray
- name: top-Tsgpc-BPbt
  first_rack: top
  top:
  - small_bowl
  - glass
  - small_plate
  - cup
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tscg-BpPtb
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - small_plate
  - big_plate
  - tray
  - big_bowl
- name: top-Tgc-BtPbsp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
  - small_bowl
  - small_plate
- name: top-Tpgc-BtPsb
  first_rack: top
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - tray
  - big_plate
  - small_bowl
  - big_bowl
- name: bottom-Tcg-BPbpts
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - tray
  - small_bowl
- name: bottom-Tcg-BPsbpt
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - small_bowl
  - big_bowl
  - small_plate
  - tray
- name: bottom-Tgsc-BpPtb
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - small_plate
  - big_plate
  - tray
  - big_bowl
- name: top-Tcg-BbtPsp
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_bowl
  - small_plate
- name: bottom-Tgcs-BpPtb
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - small_plate
  - big_plate
  - tray
  - big_bowl
- name: top-Tgc-BpPtsb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - big_plate
  - tray
  - small_bowl
  - big_bowl
- name: bottom-Tcgps-BbPt
  first_rack: bottom
  top:
  - cup
  - glass
  - small_plate
  - small_bowl
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tcg-BbtspP
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - tray
  - small_bowl
  - small_plate
  - big_plate
- name: bottom-Tpcg-BsbtP
  first_rack: bottom
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - small_bowl
  - big_bowl
  - tray
  - big_plate
- name: top-Tsgc-BbptP
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - big_bowl
  - small_plate
  - tray
  - big_plate
- name: top-Tcg-BpbtsP
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_bowl
  - tray
  - small_bowl
  - big_plate
- name: top-Tcgp-BtbsP
  first_rack: top
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - tray
  - big_bowl
  - small_bowl
  - big_plate
- name: bottom-Tscpg-BtPb
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - small_plate
  - glass
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tgc-BbPstp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - tray
  - small_plate
- name: bottom-Tgc-BtPbsp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
  - small_bowl
  - small_plate
- name: top-Tcg-BbPpst
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - small_bowl
  - tray
- name: top-Tgc-BsptPb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - small_plate
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tcsgp-BbtP
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  - small_plate
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tcsgp-BtbP
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  - small_plate
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: top-Tcsg-BbpPt
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - small_plate
  - big_plate
  - tray
- name: bottom-Tgsc-BPbpt
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - tray
- name: top-Tgcs-BPtbp
  first_rack: top
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - big_plate
  - tray
  - big_bowl
  - small_plate
- name: top-Tpcg-BstbP
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - small_bowl
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tgc-BtPbps
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
  - small_plate
  - small_bowl
- name: top-Tcsg-BpPtb
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - small_plate
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tcgs-BPpbt
  first_rack: bottom
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - big_plate
  - small_plate
  - big_bowl
  - tray
- name: top-Tgcp-BbtPs
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_bowl
- name: top-Tcpgs-BtPb
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  - small_bowl
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tgc-BspbPt
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - small_plate
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tcgp-BbstP
  first_rack: bottom
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - big_bowl
  - small_bowl
  - tray
  - big_plate
- name: bottom-Tgc-BpstbP
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - small_bowl
  - tray
  - big_bowl
  - big_plate
- name: top-Tgpcs-BbtP
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  - small_bowl
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tgcps-BtbP
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  - small_bowl
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: top-Tcg-BPtbsp
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - tray
  - big_bowl
  - small_bowl
  - small_plate
- name: top-Tgc-BtbsPp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - small_bowl
  - big_plate
  - small_plate
- name: top-Tgc-BPstbp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - small_bowl
  - tray
  - big_bowl
  - small_plate
- name: bottom-Tcg-BbpPst
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - small_plate
  - big_plate
  - small_bowl
  - tray
- name: top-Tgc-BPtbsp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - tray
  - big_bowl
  - small_bowl
  - small_plate
- name: bottom-Tscpg-BtbP
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - small_plate
  - glass
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: top-Tgscp-BPbt
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  - small_plate
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tcgp-BPtsb
  first_rack: bottom
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - big_plate
  - tray
  - small_bowl
  - big_bowl
- name: top-Tcg-BsbPtp
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - big_bowl
  - big_plate
  - tray
  - small_plate
- name: top-Tcsg-BtbPp
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_plate
- name: top-Tcpg-BPtsb
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - big_plate
  - tray
  - small_bowl
  - big_bowl
- name: top-Tgpsc-BPtb
  first_rack: top
  top:
  - glass
  - small_plate
  - small_bowl
  - cup
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tsgc-BtbPp
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_plate
- name: top-Tcgp-BPbst
  first_rack: top
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - big_plate
  - big_bowl
  - small_bowl
  - tray
- name: bottom-Tgc-BstpPb
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - tray
  - small_plate
  - big_plate
  - big_bowl
- name: top-Tgc-BtspPb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - tray
  - small_bowl
  - small_plate
  - big_plate
  - big_bowl
- name: bottom-Tcpg-BtPsb
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - tray
  - big_plate
  - small_bowl
  - big_bowl
- name: top-Tpcg-BbPts
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_bowl
- name: bottom-Tcpg-BbPts
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_bowl
- name: bottom-Tpcg-BPbts
  first_rack: bottom
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_bowl
- name: bottom-Tgcp-BbsPt
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - tray
- name: bottom-Tcsgp-BtPb
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  - small_plate
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tgpc-BtPsb
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - tray
  - big_plate
  - small_bowl
  - big_bowl
- name: top-Tgc-BPbpts
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - tray
  - small_bowl
- name: bottom-Tgcp-BPbts
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_bowl
- name: top-Tcsgp-BbPt
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  - small_plate
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tgpc-BPtbs
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_plate
  - tray
  - big_bowl
  - small_bowl
- name: top-Tscg-BptPb
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - small_plate
  - tray
  - big_plate
  - big_bowl
- name: top-Tcpgs-BbtP
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  - small_bowl
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tcg-BpbPst
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_bowl
  - big_plate
  - small_bowl
  - tray
- name: bottom-Tgcs-BbPtp
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_plate
- name: bottom-Tcg-BsbtpP
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - big_bowl
  - tray
  - small_plate
  - big_plate
- name: bottom-Tgcp-BsbtP
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - small_bowl
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tpcsg-BtPb
  first_rack: bottom
  top:
  - small_plate
  - cup
  - small_bowl
  - glass
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tpgcs-BbtP
  first_rack: top
  top:
  - small_plate
  - glass
  - cup
  - small_bowl
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tgc-BPbpts
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - tray
  - small_bowl
- name: top-Tgc-BbsPtp
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - tray
  - small_plate
- name: top-Tcsg-BbPtp
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_plate
- name: top-Tgcp-BPtbs
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - big_plate
  - tray
  - big_bowl
  - small_bowl
- name: top-Tgcs-BpPbt
  first_rack: top
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - small_plate
  - big_plate
  - big_bowl
  - tray
- name: top-Tpgc-BPbts
  first_rack: top
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_bowl
- name: top-Tsgc-BbtpP
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - big_bowl
  - tray
  - small_plate
  - big_plate
- name: top-Tcsg-BPptb
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
- name: bottom-Tcg-BpbsPt
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_bowl
  - small_bowl
  - big_plate
  - tray
- name: bottom-Tgsc-BPptb
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
- name: bottom-Tgc-BsbPpt
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: bottom-Tcg-BPspbt
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - small_bowl
  - small_plate
  - big_bowl
  - tray
- name: bottom-Tgc-BtbsPp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - small_bowl
  - big_plate
  - small_plate
- name: bottom-Tpsgc-BPbt
  first_rack: bottom
  top:
  - small_plate
  - small_bowl
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tpcg-BtPsb
  first_rack: bottom
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - tray
  - big_plate
  - small_bowl
  - big_bowl
- name: top-Tpsgc-BPbt
  first_rack: top
  top:
  - small_plate
  - small_bowl
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: top-Tcg-BPsptb
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_plate
  - small_bowl
  - small_plate
  - tray
  - big_bowl
- name: bottom-Tgcs-BPbtp
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_plate
- name: bottom-Tpgcs-BbtP
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  - small_bowl
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tcspg-BbtP
  first_rack: top
  top:
  - cup
  - small_bowl
  - small_plate
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tcsg-BptbP
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - small_plate
  - tray
  - big_bowl
  - big_plate
- name: top-Tgc-BspPbt
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - small_plate
  - big_plate
  - big_bowl
  - tray
- name: top-Tcgsp-BPtb
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  - small_plate
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tpgc-BtbPs
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_bowl
- name: top-Tcpg-BbtPs
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_bowl
- name: bottom-Tspgc-BbtP
  first_rack: bottom
  top:
  - small_bowl
  - small_plate
  - glass
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tgsc-BpbPt
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - small_plate
  - big_bowl
  - big_plate
  - tray
- name: top-Tcg-BpstbP
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - small_bowl
  - tray
  - big_bowl
  - big_plate
- name: top-Tgc-BPtbps
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - tray
  - big_bowl
  - small_plate
  - small_bowl
- name: top-Tcgs-BptbP
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - small_plate
  - tray
  - big_bowl
  - big_plate
- name: top-Tpsgc-BPtb
  first_rack: top
  top:
  - small_plate
  - small_bowl
  - glass
  - cup
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tcg-BspPbt
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - small_plate
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tscg-BPpbt
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_plate
  - small_plate
  - big_bowl
  - tray
- name: bottom-Tgcs-BptPb
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - small_plate
  - tray
  - big_plate
  - big_bowl
- name: top-Tpcg-BPbst
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_plate
  - big_bowl
  - small_bowl
  - tray
- name: top-Tgpsc-BPbt
  first_rack: top
  top:
  - glass
  - small_plate
  - small_bowl
  - cup
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: top-Tgc-BtbpPs
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - small_plate
  - big_plate
  - small_bowl
- name: bottom-Tspcg-BPtb
  first_rack: bottom
  top:
  - small_bowl
  - small_plate
  - cup
  - glass
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tcgs-BbPpt
  first_rack: bottom
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: top-Tcgs-BtbPp
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_plate
- name: top-Tcspg-BPtb
  first_rack: top
  top:
  - cup
  - small_bowl
  - small_plate
  - glass
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: top-Tpcg-BstPb
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - small_bowl
  - tray
  - big_plate
  - big_bowl
- name: top-Tcpg-BtsPb
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - tray
  - small_bowl
  - big_plate
  - big_bowl
- name: top-Tgpsc-BbtP
  first_rack: top
  top:
  - glass
  - small_plate
  - small_bowl
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tgpc-BbtsP
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_bowl
  - tray
  - small_bowl
  - big_plate
- name: bottom-Tgcps-BbPt
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  - small_bowl
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: top-Tgcp-BsPbt
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tgc-BtbPsp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_bowl
  - small_plate
- name: bottom-Tcsg-BPtpb
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_plate
  - tray
  - small_plate
  - big_bowl
- name: bottom-Tgpc-BtbsP
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - tray
  - big_bowl
  - small_bowl
  - big_plate
- name: bottom-Tcgs-BtPbp
  first_rack: bottom
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - tray
  - big_plate
  - big_bowl
  - small_plate
- name: bottom-Tgc-BbtPsp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_bowl
  - small_plate
- name: bottom-Tscpg-BPtb
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - small_plate
  - glass
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: top-Tcg-BsptbP
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - small_plate
  - tray
  - big_bowl
  - big_plate
- name: top-Tsgc-BbPtp
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_plate
- name: bottom-Tspgc-BPbt
  first_rack: bottom
  top:
  - small_bowl
  - small_plate
  - glass
  - cup
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: top-Tgc-BtpsbP
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - tray
  - small_plate
  - small_bowl
  - big_bowl
  - big_plate
- name: bottom-Tspcg-BPbt
  first_rack: bottom
  top:
  - small_bowl
  - small_plate
  - cup
  - glass
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: top-Tgc-BsPptb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - big_plate
  - small_plate
  - tray
  - big_bowl
- name: bottom-Tcg-BbstPp
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - small_bowl
  - tray
  - big_plate
  - small_plate
- name: top-Tcg-BtPspb
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - tray
  - big_plate
  - small_bowl
  - small_plate
  - big_bowl
- name: top-Tpgc-BsbPt
  first_rack: top
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - small_bowl
  - big_bowl
  - big_plate
  - tray
- name: top-Tsgc-BPptb
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
- name: bottom-Tgc-BtspPb
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - tray
  - small_bowl
  - small_plate
  - big_plate
  - big_bowl
- name: bottom-Tgcp-BsPbt
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - small_bowl
  - big_plate
  - big_bowl
  - tray
- name: top-Tpcg-BsbPt
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - small_bowl
  - big_bowl
  - big_plate
  - tray
- name: top-Tcpg-BsbPt
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - small_bowl
  - big_bowl
  - big_plate
  - tray
- name: top-Tgc-BpbPst
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - big_bowl
  - big_plate
  - small_bowl
  - tray
- name: top-Tsgcp-BPbt
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  - small_plate
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tpcg-BstPb
  first_rack: bottom
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - small_bowl
  - tray
  - big_plate
  - big_bowl
- name: top-Tcg-BpPtsb
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - big_plate
  - tray
  - small_bowl
  - big_bowl
- name: bottom-Tpgcs-BtPb
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  - small_bowl
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tgc-BPspbt
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - small_bowl
  - small_plate
  - big_bowl
  - tray
- name: bottom-Tcg-BsptbP
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - small_plate
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tgpc-BPtsb
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_plate
  - tray
  - small_bowl
  - big_bowl
- name: bottom-Tgc-BPtbsp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - tray
  - big_bowl
  - small_bowl
  - small_plate
- name: bottom-Tsgc-BptPb
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - small_plate
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tcg-BbPpts
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - tray
  - small_bowl
- name: bottom-Tcpg-BPtbs
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - big_plate
  - tray
  - big_bowl
  - small_bowl
- name: top-Tgcp-BPstb
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - big_plate
  - small_bowl
  - tray
  - big_bowl
- name: bottom-Tgsc-BbPpt
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: top-Tgpc-BstPb
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - small_bowl
  - tray
  - big_plate
  - big_bowl
- name: top-Tgc-BPsptb
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - small_bowl
  - small_plate
  - tray
  - big_bowl
- name: top-Tpcg-BPtsb
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_plate
  - tray
  - small_bowl
  - big_bowl
- name: top-Tsgcp-BtbP
  first_rack: top
  top:
  - small_bowl
  - glass
  - cup
  - small_plate
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tgcs-BPptb
  first_rack: bottom
  top:
  - glass
  - cup
  - small_bowl
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
- name: bottom-Tcg-BtPpsb
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - tray
  - big_plate
  - small_plate
  - small_bowl
  - big_bowl
- name: top-Tspgc-BtPb
  first_rack: top
  top:
  - small_bowl
  - small_plate
  - glass
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: top-Tcpgs-BtbP
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  - small_bowl
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: top-Tcg-BtbpPs
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - tray
  - big_bowl
  - small_plate
  - big_plate
  - small_bowl
- name: top-Tpgc-BbPst
  first_rack: top
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - big_bowl
  - big_plate
  - small_bowl
  - tray
- name: bottom-Tgpc-BsPtb
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - small_bowl
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tgc-BstbpP
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - tray
  - big_bowl
  - small_plate
  - big_plate
- name: top-Tcg-BbsPtp
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - tray
  - small_plate
- name: bottom-Tgc-BspbtP
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - small_plate
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tcsg-BPtbp
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_plate
  - tray
  - big_bowl
  - small_plate
- name: top-Tgc-BPptbs
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - small_plate
  - tray
  - big_bowl
  - small_bowl
- name: top-Tgsc-BtPbp
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - tray
  - big_plate
  - big_bowl
  - small_plate
- name: bottom-Tgc-BtsbPp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - tray
  - small_bowl
  - big_bowl
  - big_plate
  - small_plate
- name: bottom-Tgc-BsptbP
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - small_plate
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tgc-BpstPb
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - small_bowl
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tscg-BbpPt
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_bowl
  - small_plate
  - big_plate
  - tray
- name: top-Tgsc-BbPpt
  first_rack: top
  top:
  - glass
  - small_bowl
  - cup
  bottom:
  - big_bowl
  - big_plate
  - small_plate
  - tray
- name: bottom-Tpscg-BtPb
  first_rack: bottom
  top:
  - small_plate
  - small_bowl
  - cup
  - glass
  bottom:
  - tray
  - big_plate
  - big_bowl
- name: bottom-Tgcp-BbtPs
  first_rack: bottom
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - big_bowl
  - tray
  - big_plate
  - small_bowl
- name: bottom-Tpcg-BbstP
  first_rack: bottom
  top:
  - small_plate
  - cup
  - glass
  bottom:
  - big_bowl
  - small_bowl
  - tray
  - big_plate
- name: bottom-Tgc-BPtsbp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - big_plate
  - tray
  - small_bowl
  - big_bowl
  - small_plate
- name: bottom-Tgc-BptbPs
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - tray
  - big_bowl
  - big_plate
  - small_bowl
- name: bottom-Tgc-BstbPp
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_bowl
  - tray
  - big_bowl
  - big_plate
  - small_plate
- name: bottom-Tgc-BptsPb
  first_rack: bottom
  top:
  - glass
  - cup
  bottom:
  - small_plate
  - tray
  - small_bowl
  - big_plate
  - big_bowl
- name: bottom-Tgspc-BbtP
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - small_plate
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: top-Tcg-BbPtsp
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_bowl
  - small_plate
- name: top-Tcpg-BbsPt
  first_rack: top
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - tray
- name: top-Tcsg-BPbpt
  first_rack: top
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_plate
  - big_bowl
  - small_plate
  - tray
- name: top-Tgpc-BbsPt
  first_rack: top
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - big_bowl
  - small_bowl
  - big_plate
  - tray
- name: top-Tscgp-BPtb
  first_rack: top
  top:
  - small_bowl
  - cup
  - glass
  - small_plate
  bottom:
  - big_plate
  - tray
  - big_bowl
- name: bottom-Tcg-BsptPb
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - small_bowl
  - small_plate
  - tray
  - big_plate
  - big_bowl
- name: top-Tgcp-BtbPs
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_bowl
- name: bottom-Tsgc-BtbpP
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - tray
  - big_bowl
  - small_plate
  - big_plate
- name: bottom-Tpgc-BstbP
  first_rack: bottom
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - small_bowl
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tsgcp-BbPt
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  - small_plate
  bottom:
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tcpg-BtbPs
  first_rack: bottom
  top:
  - cup
  - small_plate
  - glass
  bottom:
  - tray
  - big_bowl
  - big_plate
  - small_bowl
- name: top-Tgcp-BtPsb
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - tray
  - big_plate
  - small_bowl
  - big_bowl
- name: top-Tsgpc-BbtP
  first_rack: top
  top:
  - small_bowl
  - glass
  - small_plate
  - cup
  bottom:
  - big_bowl
  - tray
  - big_plate
- name: bottom-Tcsg-BbPtp
  first_rack: bottom
  top:
  - cup
  - small_bowl
  - glass
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_plate
- name: bottom-Tcg-BbstpP
  first_rack: bottom
  top:
  - cup
  - glass
  bottom:
  - big_bowl
  - small_bowl
  - tray
  - small_plate
  - big_plate
- name: top-Tpcgs-BtbP
  first_rack: top
  top:
  - small_plate
  - cup
  - glass
  - small_bowl
  bottom:
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tgpc-BstbP
  first_rack: bottom
  top:
  - glass
  - small_plate
  - cup
  bottom:
  - small_bowl
  - tray
  - big_bowl
  - big_plate
- name: bottom-Tgscp-BPbt
  first_rack: bottom
  top:
  - glass
  - small_bowl
  - cup
  - small_plate
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: top-Tgc-BbpstP
  first_rack: top
  top:
  - glass
  - cup
  bottom:
  - big_bowl
  - small_plate
  - small_bowl
  - tray
  - big_plate
- name: top-Tcg-BpsPbt
  first_rack: top
  top:
  - cup
  - glass
  bottom:
  - small_plate
  - small_bowl
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tsgc-BbpPt
  first_rack: bottom
  top:
  - small_bowl
  - glass
  - cup
  bottom:
  - big_bowl
  - small_plate
  - big_plate
  - tray
- name: top-Tcgp-BbPts
  first_rack: top
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - big_bowl
  - big_plate
  - tray
  - small_bowl
- name: top-Tgcp-BsbPt
  first_rack: top
  top:
  - glass
  - cup
  - small_plate
  bottom:
  - small_bowl
  - big_bowl
  - big_plate
  - tray
- name: bottom-Tcgp-BtbsP
  first_rack: bottom
  top:
  - cup
  - glass
  - small_plate
  bottom:
  - tray
  - big_bowl
  - small_bowl
  - big_plate
- name: bottom-Tscgp-BPbt
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  - small_plate
  bottom:
  - big_plate
  - big_bowl
  - tray
- name: bottom-Tscg-BPbtp
  first_rack: bottom
  top:
  - small_bowl
  - cup
  - glass
  bottom:
  - big_plate
  - big_bowl
  - tray
  - small_plate
- name: top-Tcgs-BbpPt
  first_rack: top
  top:
  - cup
  - glass
  - small_bowl
  bottom:
  - big_bowl
  - small_plate
  - big_plate
  - tray
