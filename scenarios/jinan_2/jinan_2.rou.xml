<routes>
  <vType id="standard" length="5" minGap="2.5" accel="2.0" decel="4.5" maxSpeed="11.111" tau="2" sigma="0" speedDev="0"/>
  <vehicle id="flow_0" type="standard" depart="0.26" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1" type="standard" depart="0.61" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2" type="standard" depart="0.61" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3" type="standard" depart="1.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4" type="standard" depart="1.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5" type="standard" depart="2.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_6" type="standard" depart="3.36" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_7" type="standard" depart="4.07" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_8" type="standard" depart="4.36" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_9" type="standard" depart="4.98" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_10" type="standard" depart="5.25" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_11" type="standard" depart="5.28" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_12" type="standard" depart="5.53" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_13" type="standard" depart="7.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_14" type="standard" depart="7.66" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_15" type="standard" depart="7.81" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_16" type="standard" depart="8.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_17" type="standard" depart="8.32" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_18" type="standard" depart="10.36" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_19" type="standard" depart="11.50" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_20" type="standard" depart="11.65" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_21" type="standard" depart="12.58" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_22" type="standard" depart="12.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_23" type="standard" depart="13.27" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_24" type="standard" depart="13.41" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_25" type="standard" depart="14.24" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_26" type="standard" depart="14.30" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_27" type="standard" depart="14.93" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_28" type="standard" depart="15.63" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_29" type="standard" depart="15.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_30" type="standard" depart="16.17" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_31" type="standard" depart="16.52" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_32" type="standard" depart="16.86" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_33" type="standard" depart="17.00" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_34" type="standard" depart="17.50" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_35" type="standard" depart="17.51" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_36" type="standard" depart="17.51" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_37" type="standard" depart="18.38" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_38" type="standard" depart="18.49" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_39" type="standard" depart="18.68" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_40" type="standard" depart="19.01" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_41" type="standard" depart="19.47" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_42" type="standard" depart="19.72" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_43" type="standard" depart="20.07" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_44" type="standard" depart="21.20" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_45" type="standard" depart="22.61" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_46" type="standard" depart="23.58" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_47" type="standard" depart="23.92" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_48" type="standard" depart="24.36" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_49" type="standard" depart="24.36" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_50" type="standard" depart="28.22" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_51" type="standard" depart="28.75" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_52" type="standard" depart="29.62" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_53" type="standard" depart="29.65" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_54" type="standard" depart="30.78" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_55" type="standard" depart="31.25" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_56" type="standard" depart="33.39" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_57" type="standard" depart="33.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_58" type="standard" depart="35.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_59" type="standard" depart="36.87" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_60" type="standard" depart="37.70" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_61" type="standard" depart="37.83" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_62" type="standard" depart="38.13" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_63" type="standard" depart="38.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_64" type="standard" depart="38.76" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_65" type="standard" depart="40.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_66" type="standard" depart="40.11" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_67" type="standard" depart="40.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_68" type="standard" depart="40.73" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_69" type="standard" depart="40.94" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_70" type="standard" depart="41.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_71" type="standard" depart="41.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_72" type="standard" depart="42.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_73" type="standard" depart="42.59" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_74" type="standard" depart="43.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_75" type="standard" depart="48.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_76" type="standard" depart="49.95" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_77" type="standard" depart="50.11" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_78" type="standard" depart="50.76" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_79" type="standard" depart="51.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_80" type="standard" depart="51.40" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_81" type="standard" depart="52.52" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_82" type="standard" depart="54.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_83" type="standard" depart="54.58" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_84" type="standard" depart="55.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_85" type="standard" depart="55.59" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_86" type="standard" depart="56.52" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_87" type="standard" depart="58.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_88" type="standard" depart="58.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_89" type="standard" depart="59.07" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_90" type="standard" depart="59.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_91" type="standard" depart="59.39" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_92" type="standard" depart="59.47" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_93" type="standard" depart="60.03" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_94" type="standard" depart="60.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_95" type="standard" depart="60.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_96" type="standard" depart="61.12" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_97" type="standard" depart="61.60" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_98" type="standard" depart="63.14" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_99" type="standard" depart="63.39" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_100" type="standard" depart="64.20" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_101" type="standard" depart="64.39" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_102" type="standard" depart="64.59" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_103" type="standard" depart="65.21" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_104" type="standard" depart="65.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_105" type="standard" depart="65.77" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_106" type="standard" depart="66.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_107" type="standard" depart="67.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_108" type="standard" depart="68.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_109" type="standard" depart="69.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_110" type="standard" depart="69.47" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_111" type="standard" depart="69.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_112" type="standard" depart="71.69" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_113" type="standard" depart="71.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_114" type="standard" depart="72.60" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_115" type="standard" depart="73.22" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_116" type="standard" depart="73.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_117" type="standard" depart="73.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_118" type="standard" depart="75.98" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_119" type="standard" depart="76.79" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_120" type="standard" depart="76.81" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_121" type="standard" depart="77.78" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_122" type="standard" depart="78.33" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_123" type="standard" depart="78.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_124" type="standard" depart="78.98" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_125" type="standard" depart="79.01" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_126" type="standard" depart="79.10" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_127" type="standard" depart="79.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_128" type="standard" depart="80.41" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_129" type="standard" depart="82.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_130" type="standard" depart="82.92" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_131" type="standard" depart="83.52" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_132" type="standard" depart="83.58" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_133" type="standard" depart="84.08" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_134" type="standard" depart="84.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_135" type="standard" depart="86.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_136" type="standard" depart="87.66" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_137" type="standard" depart="87.73" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_138" type="standard" depart="88.01" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_139" type="standard" depart="88.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_140" type="standard" depart="89.89" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_141" type="standard" depart="89.99" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_142" type="standard" depart="91.27" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_143" type="standard" depart="92.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_144" type="standard" depart="93.35" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_145" type="standard" depart="93.51" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_146" type="standard" depart="98.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_147" type="standard" depart="98.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_148" type="standard" depart="99.83" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_149" type="standard" depart="99.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_150" type="standard" depart="100.09" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_151" type="standard" depart="100.20" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_152" type="standard" depart="100.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_153" type="standard" depart="101.07" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_154" type="standard" depart="101.13" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_155" type="standard" depart="102.24" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_156" type="standard" depart="102.83" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_157" type="standard" depart="104.22" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_158" type="standard" depart="106.44" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_159" type="standard" depart="106.98" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_160" type="standard" depart="107.35" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_161" type="standard" depart="107.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_162" type="standard" depart="109.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_163" type="standard" depart="110.21" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_164" type="standard" depart="111.74" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_165" type="standard" depart="112.01" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_166" type="standard" depart="112.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_167" type="standard" depart="112.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_168" type="standard" depart="112.45" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_169" type="standard" depart="112.53" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_170" type="standard" depart="112.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_171" type="standard" depart="115.53" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_172" type="standard" depart="116.74" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_173" type="standard" depart="117.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_174" type="standard" depart="117.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_175" type="standard" depart="117.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_176" type="standard" depart="117.62" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_177" type="standard" depart="118.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_178" type="standard" depart="118.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_179" type="standard" depart="119.77" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_180" type="standard" depart="120.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_181" type="standard" depart="120.20" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_182" type="standard" depart="121.42" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_183" type="standard" depart="121.80" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_184" type="standard" depart="122.08" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_185" type="standard" depart="123.53" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_186" type="standard" depart="123.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_187" type="standard" depart="124.51" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_188" type="standard" depart="126.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_189" type="standard" depart="127.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_190" type="standard" depart="128.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_191" type="standard" depart="130.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_192" type="standard" depart="131.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_193" type="standard" depart="131.29" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_194" type="standard" depart="131.37" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_195" type="standard" depart="131.81" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_196" type="standard" depart="132.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_197" type="standard" depart="132.26" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_198" type="standard" depart="133.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_199" type="standard" depart="133.56" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_200" type="standard" depart="133.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_201" type="standard" depart="133.96" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_202" type="standard" depart="133.98" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_203" type="standard" depart="134.41" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_204" type="standard" depart="134.58" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_205" type="standard" depart="137.05" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_206" type="standard" depart="137.52" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_207" type="standard" depart="137.69" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_208" type="standard" depart="138.15" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_209" type="standard" depart="138.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_210" type="standard" depart="138.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_211" type="standard" depart="138.72" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_212" type="standard" depart="138.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_213" type="standard" depart="139.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_214" type="standard" depart="139.06" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_215" type="standard" depart="139.32" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_216" type="standard" depart="141.22" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_217" type="standard" depart="141.52" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_218" type="standard" depart="142.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_219" type="standard" depart="142.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_220" type="standard" depart="142.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_221" type="standard" depart="144.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_222" type="standard" depart="144.58" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_223" type="standard" depart="144.74" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_224" type="standard" depart="146.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_225" type="standard" depart="146.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_226" type="standard" depart="147.00" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_227" type="standard" depart="147.80" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_228" type="standard" depart="148.78" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_229" type="standard" depart="150.35" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_230" type="standard" depart="151.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_231" type="standard" depart="152.69" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_232" type="standard" depart="153.39" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_233" type="standard" depart="153.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_234" type="standard" depart="153.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_235" type="standard" depart="155.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_236" type="standard" depart="155.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_237" type="standard" depart="156.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_238" type="standard" depart="158.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_239" type="standard" depart="158.61" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_240" type="standard" depart="158.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_241" type="standard" depart="160.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_242" type="standard" depart="161.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_243" type="standard" depart="161.81" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_244" type="standard" depart="161.96" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_245" type="standard" depart="163.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_246" type="standard" depart="163.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_247" type="standard" depart="163.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_248" type="standard" depart="163.74" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_249" type="standard" depart="163.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_250" type="standard" depart="163.93" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_251" type="standard" depart="164.74" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_252" type="standard" depart="165.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_253" type="standard" depart="165.23" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_254" type="standard" depart="167.76" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_255" type="standard" depart="169.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_256" type="standard" depart="170.24" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_257" type="standard" depart="171.26" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_258" type="standard" depart="171.61" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_259" type="standard" depart="171.73" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_260" type="standard" depart="171.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_261" type="standard" depart="172.38" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_262" type="standard" depart="172.43" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_263" type="standard" depart="172.56" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_264" type="standard" depart="173.74" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_265" type="standard" depart="173.97" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_266" type="standard" depart="174.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_267" type="standard" depart="174.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_268" type="standard" depart="175.20" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_269" type="standard" depart="175.30" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_270" type="standard" depart="175.44" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_271" type="standard" depart="175.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_272" type="standard" depart="176.71" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_273" type="standard" depart="177.05" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_274" type="standard" depart="178.02" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_275" type="standard" depart="178.02" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_276" type="standard" depart="178.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_277" type="standard" depart="178.86" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_278" type="standard" depart="179.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_279" type="standard" depart="180.25" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_280" type="standard" depart="180.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_281" type="standard" depart="180.34" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_282" type="standard" depart="181.16" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_283" type="standard" depart="181.28" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_284" type="standard" depart="182.30" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_285" type="standard" depart="182.67" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_286" type="standard" depart="183.77" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_287" type="standard" depart="183.77" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_288" type="standard" depart="183.93" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_289" type="standard" depart="183.94" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_290" type="standard" depart="184.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_291" type="standard" depart="185.11" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_292" type="standard" depart="185.17" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_293" type="standard" depart="185.23" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_294" type="standard" depart="185.29" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_295" type="standard" depart="185.37" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_296" type="standard" depart="185.79" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_297" type="standard" depart="186.83" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_298" type="standard" depart="186.89" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_299" type="standard" depart="187.87" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_300" type="standard" depart="188.16" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_301" type="standard" depart="188.90" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_302" type="standard" depart="188.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_303" type="standard" depart="189.36" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_304" type="standard" depart="189.84" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_305" type="standard" depart="190.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_306" type="standard" depart="190.03" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_307" type="standard" depart="190.77" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_308" type="standard" depart="190.84" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_309" type="standard" depart="190.95" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_310" type="standard" depart="191.31" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_311" type="standard" depart="191.33" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_312" type="standard" depart="191.75" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_313" type="standard" depart="191.92" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_314" type="standard" depart="191.93" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_315" type="standard" depart="192.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_316" type="standard" depart="192.69" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_317" type="standard" depart="193.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_318" type="standard" depart="194.78" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_319" type="standard" depart="194.81" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_320" type="standard" depart="195.57" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_321" type="standard" depart="197.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_322" type="standard" depart="197.17" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_323" type="standard" depart="197.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_324" type="standard" depart="197.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_325" type="standard" depart="197.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_326" type="standard" depart="198.22" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_327" type="standard" depart="198.60" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_328" type="standard" depart="198.74" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_329" type="standard" depart="198.78" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_330" type="standard" depart="198.81" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_331" type="standard" depart="199.55" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_332" type="standard" depart="199.77" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_333" type="standard" depart="200.76" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_334" type="standard" depart="201.86" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_335" type="standard" depart="202.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_336" type="standard" depart="202.64" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_337" type="standard" depart="202.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_338" type="standard" depart="202.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_339" type="standard" depart="204.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_340" type="standard" depart="205.10" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_341" type="standard" depart="205.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_342" type="standard" depart="208.12" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_343" type="standard" depart="208.38" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_344" type="standard" depart="208.64" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_345" type="standard" depart="208.79" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_346" type="standard" depart="208.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_347" type="standard" depart="209.51" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_348" type="standard" depart="210.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_349" type="standard" depart="210.27" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_350" type="standard" depart="210.74" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_351" type="standard" depart="213.52" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_352" type="standard" depart="213.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_353" type="standard" depart="213.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_354" type="standard" depart="214.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_355" type="standard" depart="214.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_356" type="standard" depart="214.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_357" type="standard" depart="214.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_358" type="standard" depart="214.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_359" type="standard" depart="214.71" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_360" type="standard" depart="215.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_361" type="standard" depart="215.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_362" type="standard" depart="216.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_363" type="standard" depart="216.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_364" type="standard" depart="217.28" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_365" type="standard" depart="217.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_366" type="standard" depart="217.75" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_367" type="standard" depart="220.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_368" type="standard" depart="220.18" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_369" type="standard" depart="220.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_370" type="standard" depart="220.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_371" type="standard" depart="221.16" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_372" type="standard" depart="223.49" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_373" type="standard" depart="223.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_374" type="standard" depart="223.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_375" type="standard" depart="223.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_376" type="standard" depart="225.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_377" type="standard" depart="225.34" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_378" type="standard" depart="226.27" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_379" type="standard" depart="226.30" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_380" type="standard" depart="226.51" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_381" type="standard" depart="227.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_382" type="standard" depart="227.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_383" type="standard" depart="228.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_384" type="standard" depart="228.36" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_385" type="standard" depart="228.62" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_386" type="standard" depart="229.44" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_387" type="standard" depart="229.91" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_388" type="standard" depart="230.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_389" type="standard" depart="233.06" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_390" type="standard" depart="233.08" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_391" type="standard" depart="233.11" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_392" type="standard" depart="234.72" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_393" type="standard" depart="235.61" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_394" type="standard" depart="238.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_395" type="standard" depart="239.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_396" type="standard" depart="239.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_397" type="standard" depart="240.39" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_398" type="standard" depart="240.89" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_399" type="standard" depart="240.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_400" type="standard" depart="241.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_401" type="standard" depart="241.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_402" type="standard" depart="242.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_403" type="standard" depart="242.16" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_404" type="standard" depart="243.28" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_405" type="standard" depart="243.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_406" type="standard" depart="244.74" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_407" type="standard" depart="246.50" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_408" type="standard" depart="246.52" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_409" type="standard" depart="246.54" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_410" type="standard" depart="248.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_411" type="standard" depart="248.30" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_412" type="standard" depart="248.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_413" type="standard" depart="248.39" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_414" type="standard" depart="248.84" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_415" type="standard" depart="249.82" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_416" type="standard" depart="250.14" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_417" type="standard" depart="250.15" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_418" type="standard" depart="250.86" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_419" type="standard" depart="250.92" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_420" type="standard" depart="250.93" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_421" type="standard" depart="251.14" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_422" type="standard" depart="252.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_423" type="standard" depart="253.06" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_424" type="standard" depart="253.14" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_425" type="standard" depart="253.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_426" type="standard" depart="253.96" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_427" type="standard" depart="254.00" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_428" type="standard" depart="255.25" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_429" type="standard" depart="255.33" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_430" type="standard" depart="255.72" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_431" type="standard" depart="256.36" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_432" type="standard" depart="256.77" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_433" type="standard" depart="257.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_434" type="standard" depart="257.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_435" type="standard" depart="257.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_436" type="standard" depart="260.78" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_437" type="standard" depart="260.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_438" type="standard" depart="260.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_439" type="standard" depart="261.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_440" type="standard" depart="261.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_441" type="standard" depart="262.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_442" type="standard" depart="265.63" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_443" type="standard" depart="267.42" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_444" type="standard" depart="268.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_445" type="standard" depart="268.71" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_446" type="standard" depart="268.73" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_447" type="standard" depart="272.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_448" type="standard" depart="273.43" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_449" type="standard" depart="273.46" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_450" type="standard" depart="275.23" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_451" type="standard" depart="275.98" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_452" type="standard" depart="276.08" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_453" type="standard" depart="276.17" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_454" type="standard" depart="276.25" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_455" type="standard" depart="279.95" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_456" type="standard" depart="280.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_457" type="standard" depart="280.56" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_458" type="standard" depart="280.65" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_459" type="standard" depart="280.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_460" type="standard" depart="280.90" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_461" type="standard" depart="280.95" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_462" type="standard" depart="281.03" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_463" type="standard" depart="282.29" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_464" type="standard" depart="282.41" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_465" type="standard" depart="286.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_466" type="standard" depart="290.21" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_467" type="standard" depart="291.49" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_468" type="standard" depart="292.79" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_469" type="standard" depart="293.12" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_470" type="standard" depart="293.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_471" type="standard" depart="294.39" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_472" type="standard" depart="294.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_473" type="standard" depart="294.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_474" type="standard" depart="295.10" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_475" type="standard" depart="295.13" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_476" type="standard" depart="295.20" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_477" type="standard" depart="295.21" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_478" type="standard" depart="295.77" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_479" type="standard" depart="295.82" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_480" type="standard" depart="296.06" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_481" type="standard" depart="296.69" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_482" type="standard" depart="298.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_483" type="standard" depart="299.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_484" type="standard" depart="299.06" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_485" type="standard" depart="299.21" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_486" type="standard" depart="299.21" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_487" type="standard" depart="299.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_488" type="standard" depart="299.26" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_489" type="standard" depart="299.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_490" type="standard" depart="299.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_491" type="standard" depart="299.65" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_492" type="standard" depart="299.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_493" type="standard" depart="300.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_494" type="standard" depart="300.03" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_495" type="standard" depart="300.22" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_496" type="standard" depart="300.62" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_497" type="standard" depart="300.62" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_498" type="standard" depart="300.87" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_499" type="standard" depart="301.02" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_500" type="standard" depart="301.24" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_501" type="standard" depart="301.49" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_502" type="standard" depart="302.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_503" type="standard" depart="304.02" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_504" type="standard" depart="304.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_505" type="standard" depart="305.20" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_506" type="standard" depart="305.43" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_507" type="standard" depart="305.87" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_508" type="standard" depart="305.89" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_509" type="standard" depart="305.91" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_510" type="standard" depart="305.91" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_511" type="standard" depart="306.83" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_512" type="standard" depart="309.30" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_513" type="standard" depart="309.67" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_514" type="standard" depart="309.70" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_515" type="standard" depart="309.81" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_516" type="standard" depart="309.92" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_517" type="standard" depart="310.92" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_518" type="standard" depart="311.27" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_519" type="standard" depart="311.65" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_520" type="standard" depart="311.68" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_521" type="standard" depart="312.24" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_522" type="standard" depart="313.23" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_523" type="standard" depart="313.57" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_524" type="standard" depart="314.86" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_525" type="standard" depart="315.03" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_526" type="standard" depart="316.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_527" type="standard" depart="316.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_528" type="standard" depart="316.66" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_529" type="standard" depart="316.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_530" type="standard" depart="316.87" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_531" type="standard" depart="317.08" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_532" type="standard" depart="317.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_533" type="standard" depart="317.14" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_534" type="standard" depart="317.14" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_535" type="standard" depart="320.34" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_536" type="standard" depart="320.65" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_537" type="standard" depart="320.67" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_538" type="standard" depart="320.95" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_539" type="standard" depart="321.22" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_540" type="standard" depart="324.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_541" type="standard" depart="324.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_542" type="standard" depart="327.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_543" type="standard" depart="327.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_544" type="standard" depart="328.35" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_545" type="standard" depart="328.71" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_546" type="standard" depart="328.71" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_547" type="standard" depart="329.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_548" type="standard" depart="330.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_549" type="standard" depart="332.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_550" type="standard" depart="332.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_551" type="standard" depart="333.00" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_552" type="standard" depart="333.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_553" type="standard" depart="334.69" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_554" type="standard" depart="334.69" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_555" type="standard" depart="335.79" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_556" type="standard" depart="335.80" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_557" type="standard" depart="335.87" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_558" type="standard" depart="336.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_559" type="standard" depart="336.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_560" type="standard" depart="336.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_561" type="standard" depart="336.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_562" type="standard" depart="337.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_563" type="standard" depart="337.46" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_564" type="standard" depart="337.59" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_565" type="standard" depart="338.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_566" type="standard" depart="339.03" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_567" type="standard" depart="339.04" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_568" type="standard" depart="339.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_569" type="standard" depart="340.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_570" type="standard" depart="341.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_571" type="standard" depart="341.81" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_572" type="standard" depart="342.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_573" type="standard" depart="345.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_574" type="standard" depart="349.88" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_575" type="standard" depart="350.55" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_576" type="standard" depart="350.55" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_577" type="standard" depart="351.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_578" type="standard" depart="352.20" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_579" type="standard" depart="352.69" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_580" type="standard" depart="352.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_581" type="standard" depart="353.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_582" type="standard" depart="355.34" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_583" type="standard" depart="355.65" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_584" type="standard" depart="356.34" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_585" type="standard" depart="356.64" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_586" type="standard" depart="357.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_587" type="standard" depart="357.68" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_588" type="standard" depart="357.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_589" type="standard" depart="357.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_590" type="standard" depart="361.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_591" type="standard" depart="361.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_592" type="standard" depart="362.40" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_593" type="standard" depart="362.74" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_594" type="standard" depart="362.78" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_595" type="standard" depart="363.25" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_596" type="standard" depart="363.58" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_597" type="standard" depart="363.76" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_598" type="standard" depart="363.97" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_599" type="standard" depart="364.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_600" type="standard" depart="364.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_601" type="standard" depart="364.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_602" type="standard" depart="364.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_603" type="standard" depart="365.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_604" type="standard" depart="365.40" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_605" type="standard" depart="366.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_606" type="standard" depart="366.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_607" type="standard" depart="367.44" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_608" type="standard" depart="368.14" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_609" type="standard" depart="368.15" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_610" type="standard" depart="368.25" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_611" type="standard" depart="368.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_612" type="standard" depart="370.02" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_613" type="standard" depart="370.81" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_614" type="standard" depart="371.04" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_615" type="standard" depart="371.04" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_616" type="standard" depart="371.28" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_617" type="standard" depart="371.66" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_618" type="standard" depart="371.70" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_619" type="standard" depart="372.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_620" type="standard" depart="372.14" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_621" type="standard" depart="373.68" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_622" type="standard" depart="375.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_623" type="standard" depart="375.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_624" type="standard" depart="376.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_625" type="standard" depart="376.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_626" type="standard" depart="377.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_627" type="standard" depart="380.45" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_628" type="standard" depart="380.45" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_629" type="standard" depart="381.16" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_630" type="standard" depart="381.20" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_631" type="standard" depart="381.35" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_632" type="standard" depart="381.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_633" type="standard" depart="381.85" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_634" type="standard" depart="381.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_635" type="standard" depart="382.32" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_636" type="standard" depart="382.51" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_637" type="standard" depart="382.60" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_638" type="standard" depart="382.83" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_639" type="standard" depart="383.71" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_640" type="standard" depart="383.71" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_641" type="standard" depart="383.72" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_642" type="standard" depart="385.06" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_643" type="standard" depart="385.77" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_644" type="standard" depart="385.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_645" type="standard" depart="385.98" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_646" type="standard" depart="386.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_647" type="standard" depart="386.20" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_648" type="standard" depart="388.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_649" type="standard" depart="388.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_650" type="standard" depart="388.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_651" type="standard" depart="389.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_652" type="standard" depart="393.60" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_653" type="standard" depart="393.62" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_654" type="standard" depart="394.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_655" type="standard" depart="396.83" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_656" type="standard" depart="397.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_657" type="standard" depart="398.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_658" type="standard" depart="399.38" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_659" type="standard" depart="399.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_660" type="standard" depart="406.15" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_661" type="standard" depart="406.82" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_662" type="standard" depart="406.85" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_663" type="standard" depart="407.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_664" type="standard" depart="408.68" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_665" type="standard" depart="410.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_666" type="standard" depart="412.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_667" type="standard" depart="414.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_668" type="standard" depart="414.48" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_669" type="standard" depart="414.75" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_670" type="standard" depart="415.27" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_671" type="standard" depart="415.36" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_672" type="standard" depart="416.16" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_673" type="standard" depart="416.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_674" type="standard" depart="416.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_675" type="standard" depart="417.30" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_676" type="standard" depart="417.32" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_677" type="standard" depart="418.69" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_678" type="standard" depart="419.05" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_679" type="standard" depart="419.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_680" type="standard" depart="420.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_681" type="standard" depart="420.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_682" type="standard" depart="420.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_683" type="standard" depart="420.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_684" type="standard" depart="420.74" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_685" type="standard" depart="425.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_686" type="standard" depart="425.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_687" type="standard" depart="426.40" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_688" type="standard" depart="426.94" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_689" type="standard" depart="427.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_690" type="standard" depart="428.25" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_691" type="standard" depart="428.55" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_692" type="standard" depart="428.83" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_693" type="standard" depart="430.89" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_694" type="standard" depart="430.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_695" type="standard" depart="432.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_696" type="standard" depart="432.29" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_697" type="standard" depart="433.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_698" type="standard" depart="433.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_699" type="standard" depart="433.90" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_700" type="standard" depart="434.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_701" type="standard" depart="434.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_702" type="standard" depart="434.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_703" type="standard" depart="434.40" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_704" type="standard" depart="434.46" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_705" type="standard" depart="434.49" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_706" type="standard" depart="434.59" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_707" type="standard" depart="435.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_708" type="standard" depart="435.36" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_709" type="standard" depart="436.03" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_710" type="standard" depart="436.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_711" type="standard" depart="436.24" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_712" type="standard" depart="436.81" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_713" type="standard" depart="438.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_714" type="standard" depart="438.63" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_715" type="standard" depart="439.52" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_716" type="standard" depart="441.60" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_717" type="standard" depart="442.75" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_718" type="standard" depart="443.84" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_719" type="standard" depart="443.97" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_720" type="standard" depart="444.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_721" type="standard" depart="444.92" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_722" type="standard" depart="445.13" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_723" type="standard" depart="445.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_724" type="standard" depart="446.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_725" type="standard" depart="450.43" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_726" type="standard" depart="450.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_727" type="standard" depart="450.78" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_728" type="standard" depart="451.98" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_729" type="standard" depart="453.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_730" type="standard" depart="453.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_731" type="standard" depart="453.39" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_732" type="standard" depart="453.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_733" type="standard" depart="455.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_734" type="standard" depart="455.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_735" type="standard" depart="455.79" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_736" type="standard" depart="455.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_737" type="standard" depart="456.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_738" type="standard" depart="458.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_739" type="standard" depart="458.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_740" type="standard" depart="458.62" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_741" type="standard" depart="460.15" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_742" type="standard" depart="460.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_743" type="standard" depart="462.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_744" type="standard" depart="462.66" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_745" type="standard" depart="462.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_746" type="standard" depart="463.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_747" type="standard" depart="464.08" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_748" type="standard" depart="464.17" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_749" type="standard" depart="464.27" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_750" type="standard" depart="464.47" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_751" type="standard" depart="464.52" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_752" type="standard" depart="464.53" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_753" type="standard" depart="464.61" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_754" type="standard" depart="465.45" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_755" type="standard" depart="465.82" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_756" type="standard" depart="466.37" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_757" type="standard" depart="470.75" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_758" type="standard" depart="472.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_759" type="standard" depart="472.51" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_760" type="standard" depart="473.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_761" type="standard" depart="474.29" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_762" type="standard" depart="476.09" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_763" type="standard" depart="476.10" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_764" type="standard" depart="478.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_765" type="standard" depart="479.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_766" type="standard" depart="479.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_767" type="standard" depart="482.75" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_768" type="standard" depart="483.59" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_769" type="standard" depart="483.67" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_770" type="standard" depart="485.28" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_771" type="standard" depart="486.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_772" type="standard" depart="488.97" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_773" type="standard" depart="490.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_774" type="standard" depart="491.71" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_775" type="standard" depart="492.91" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_776" type="standard" depart="495.13" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_777" type="standard" depart="497.34" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_778" type="standard" depart="499.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_779" type="standard" depart="500.55" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_780" type="standard" depart="501.13" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_781" type="standard" depart="501.40" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_782" type="standard" depart="501.58" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_783" type="standard" depart="503.50" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_784" type="standard" depart="503.88" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_785" type="standard" depart="504.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_786" type="standard" depart="505.05" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_787" type="standard" depart="505.14" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_788" type="standard" depart="505.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_789" type="standard" depart="506.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_790" type="standard" depart="508.28" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_791" type="standard" depart="508.40" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_792" type="standard" depart="509.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_793" type="standard" depart="509.76" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_794" type="standard" depart="510.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_795" type="standard" depart="510.07" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_796" type="standard" depart="510.11" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_797" type="standard" depart="511.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_798" type="standard" depart="511.56" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_799" type="standard" depart="511.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_800" type="standard" depart="511.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_801" type="standard" depart="511.74" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_802" type="standard" depart="511.83" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_803" type="standard" depart="512.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_804" type="standard" depart="512.62" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_805" type="standard" depart="512.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_806" type="standard" depart="513.54" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_807" type="standard" depart="513.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_808" type="standard" depart="513.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_809" type="standard" depart="514.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_810" type="standard" depart="514.48" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_811" type="standard" depart="516.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_812" type="standard" depart="516.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_813" type="standard" depart="516.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_814" type="standard" depart="517.32" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_815" type="standard" depart="518.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_816" type="standard" depart="519.41" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_817" type="standard" depart="519.69" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_818" type="standard" depart="522.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_819" type="standard" depart="522.64" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_820" type="standard" depart="523.92" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_821" type="standard" depart="524.01" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_822" type="standard" depart="524.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_823" type="standard" depart="524.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_824" type="standard" depart="524.11" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_825" type="standard" depart="524.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_826" type="standard" depart="524.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_827" type="standard" depart="526.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_828" type="standard" depart="526.22" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_829" type="standard" depart="526.40" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_830" type="standard" depart="526.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_831" type="standard" depart="526.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_832" type="standard" depart="527.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_833" type="standard" depart="527.13" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_834" type="standard" depart="527.16" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_835" type="standard" depart="527.85" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_836" type="standard" depart="528.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_837" type="standard" depart="528.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_838" type="standard" depart="529.16" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_839" type="standard" depart="529.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_840" type="standard" depart="530.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_841" type="standard" depart="532.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_842" type="standard" depart="534.05" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_843" type="standard" depart="534.28" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_844" type="standard" depart="534.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_845" type="standard" depart="535.56" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_846" type="standard" depart="535.99" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_847" type="standard" depart="536.30" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_848" type="standard" depart="538.20" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_849" type="standard" depart="540.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_850" type="standard" depart="540.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_851" type="standard" depart="542.26" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_852" type="standard" depart="542.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_853" type="standard" depart="542.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_854" type="standard" depart="543.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_855" type="standard" depart="543.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_856" type="standard" depart="543.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_857" type="standard" depart="545.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_858" type="standard" depart="545.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_859" type="standard" depart="545.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_860" type="standard" depart="546.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_861" type="standard" depart="546.31" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_862" type="standard" depart="547.22" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_863" type="standard" depart="548.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_864" type="standard" depart="549.47" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_865" type="standard" depart="549.64" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_866" type="standard" depart="551.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_867" type="standard" depart="551.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_868" type="standard" depart="551.37" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_869" type="standard" depart="551.53" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_870" type="standard" depart="551.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_871" type="standard" depart="551.91" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_872" type="standard" depart="554.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_873" type="standard" depart="557.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_874" type="standard" depart="558.83" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_875" type="standard" depart="558.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_876" type="standard" depart="558.87" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_877" type="standard" depart="559.95" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_878" type="standard" depart="560.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_879" type="standard" depart="560.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_880" type="standard" depart="560.35" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_881" type="standard" depart="560.43" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_882" type="standard" depart="561.88" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_883" type="standard" depart="564.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_884" type="standard" depart="564.14" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_885" type="standard" depart="564.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_886" type="standard" depart="565.55" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_887" type="standard" depart="565.87" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_888" type="standard" depart="566.12" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_889" type="standard" depart="567.97" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_890" type="standard" depart="568.34" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_891" type="standard" depart="568.51" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_892" type="standard" depart="569.62" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_893" type="standard" depart="570.26" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_894" type="standard" depart="570.49" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_895" type="standard" depart="571.27" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_896" type="standard" depart="571.34" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_897" type="standard" depart="571.42" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_898" type="standard" depart="571.97" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_899" type="standard" depart="572.33" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_900" type="standard" depart="573.95" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_901" type="standard" depart="573.96" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_902" type="standard" depart="574.42" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_903" type="standard" depart="575.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_904" type="standard" depart="578.63" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_905" type="standard" depart="578.71" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_906" type="standard" depart="580.17" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_907" type="standard" depart="581.23" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_908" type="standard" depart="582.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_909" type="standard" depart="583.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_910" type="standard" depart="583.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_911" type="standard" depart="583.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_912" type="standard" depart="584.96" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_913" type="standard" depart="586.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_914" type="standard" depart="587.64" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_915" type="standard" depart="587.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_916" type="standard" depart="588.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_917" type="standard" depart="590.10" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_918" type="standard" depart="590.17" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_919" type="standard" depart="592.28" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_920" type="standard" depart="592.51" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_921" type="standard" depart="592.56" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_922" type="standard" depart="592.97" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_923" type="standard" depart="593.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_924" type="standard" depart="593.04" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_925" type="standard" depart="594.45" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_926" type="standard" depart="595.01" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_927" type="standard" depart="596.44" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_928" type="standard" depart="596.71" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_929" type="standard" depart="596.77" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_930" type="standard" depart="597.48" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_931" type="standard" depart="597.70" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_932" type="standard" depart="598.75" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_933" type="standard" depart="598.82" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_934" type="standard" depart="598.83" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_935" type="standard" depart="599.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_936" type="standard" depart="600.00" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_937" type="standard" depart="600.01" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_938" type="standard" depart="600.05" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_939" type="standard" depart="600.54" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_940" type="standard" depart="601.14" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_941" type="standard" depart="601.75" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_942" type="standard" depart="601.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_943" type="standard" depart="601.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_944" type="standard" depart="601.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_945" type="standard" depart="602.39" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_946" type="standard" depart="602.45" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_947" type="standard" depart="602.66" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_948" type="standard" depart="603.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_949" type="standard" depart="603.96" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_950" type="standard" depart="604.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_951" type="standard" depart="604.38" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_952" type="standard" depart="605.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_953" type="standard" depart="605.57" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_954" type="standard" depart="608.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_955" type="standard" depart="608.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_956" type="standard" depart="608.65" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_957" type="standard" depart="610.42" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_958" type="standard" depart="611.83" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_959" type="standard" depart="611.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_960" type="standard" depart="612.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_961" type="standard" depart="612.51" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_962" type="standard" depart="612.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_963" type="standard" depart="612.70" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_964" type="standard" depart="612.82" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_965" type="standard" depart="612.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_966" type="standard" depart="613.10" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_967" type="standard" depart="615.49" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_968" type="standard" depart="616.30" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_969" type="standard" depart="616.36" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_970" type="standard" depart="616.59" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_971" type="standard" depart="618.34" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_972" type="standard" depart="618.69" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_973" type="standard" depart="618.69" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_974" type="standard" depart="618.91" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_975" type="standard" depart="618.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_976" type="standard" depart="619.16" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_977" type="standard" depart="619.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_978" type="standard" depart="619.36" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_979" type="standard" depart="619.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_980" type="standard" depart="621.94" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_981" type="standard" depart="623.13" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_982" type="standard" depart="623.34" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_983" type="standard" depart="626.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_984" type="standard" depart="627.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_985" type="standard" depart="627.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_986" type="standard" depart="627.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_987" type="standard" depart="627.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_988" type="standard" depart="628.45" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_989" type="standard" depart="630.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_990" type="standard" depart="636.01" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_991" type="standard" depart="636.15" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_992" type="standard" depart="636.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_993" type="standard" depart="637.05" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_994" type="standard" depart="637.59" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_995" type="standard" depart="637.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_996" type="standard" depart="638.49" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_997" type="standard" depart="639.64" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_998" type="standard" depart="639.64" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_999" type="standard" depart="640.26" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1000" type="standard" depart="641.12" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1001" type="standard" depart="645.98" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1002" type="standard" depart="647.97" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1003" type="standard" depart="648.75" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1004" type="standard" depart="649.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1005" type="standard" depart="649.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1006" type="standard" depart="649.88" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1007" type="standard" depart="649.99" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1008" type="standard" depart="650.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1009" type="standard" depart="650.28" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1010" type="standard" depart="650.33" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1011" type="standard" depart="650.43" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1012" type="standard" depart="652.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1013" type="standard" depart="652.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1014" type="standard" depart="654.38" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1015" type="standard" depart="654.39" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1016" type="standard" depart="654.74" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_1017" type="standard" depart="655.73" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1018" type="standard" depart="656.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1019" type="standard" depart="656.32" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1020" type="standard" depart="656.54" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_1021" type="standard" depart="660.18" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1022" type="standard" depart="661.85" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1023" type="standard" depart="663.44" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1024" type="standard" depart="663.55" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1025" type="standard" depart="666.14" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1026" type="standard" depart="666.32" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1027" type="standard" depart="666.57" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1028" type="standard" depart="667.09" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1029" type="standard" depart="668.08" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1030" type="standard" depart="668.75" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1031" type="standard" depart="669.17" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1032" type="standard" depart="670.10" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1033" type="standard" depart="671.86" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1034" type="standard" depart="672.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1035" type="standard" depart="674.16" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1036" type="standard" depart="679.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1037" type="standard" depart="680.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1038" type="standard" depart="680.91" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1039" type="standard" depart="681.62" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1040" type="standard" depart="682.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1041" type="standard" depart="682.70" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1042" type="standard" depart="682.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1043" type="standard" depart="682.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1044" type="standard" depart="683.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1045" type="standard" depart="683.65" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1046" type="standard" depart="683.68" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1047" type="standard" depart="684.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1048" type="standard" depart="684.72" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1049" type="standard" depart="684.84" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1050" type="standard" depart="684.94" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1051" type="standard" depart="685.36" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1052" type="standard" depart="685.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1053" type="standard" depart="685.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1054" type="standard" depart="686.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1055" type="standard" depart="686.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1056" type="standard" depart="686.58" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1057" type="standard" depart="686.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1058" type="standard" depart="687.78" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1059" type="standard" depart="689.55" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1060" type="standard" depart="689.99" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1061" type="standard" depart="690.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1062" type="standard" depart="690.23" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1063" type="standard" depart="690.25" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1064" type="standard" depart="691.12" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1065" type="standard" depart="693.79" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1066" type="standard" depart="693.79" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1067" type="standard" depart="695.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1068" type="standard" depart="695.51" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1069" type="standard" depart="695.67" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1070" type="standard" depart="697.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1071" type="standard" depart="697.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1072" type="standard" depart="697.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1073" type="standard" depart="698.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1074" type="standard" depart="699.71" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1075" type="standard" depart="701.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1076" type="standard" depart="702.58" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1077" type="standard" depart="703.06" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1078" type="standard" depart="704.26" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1079" type="standard" depart="704.65" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1080" type="standard" depart="704.78" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1081" type="standard" depart="705.30" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1082" type="standard" depart="705.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1083" type="standard" depart="706.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1084" type="standard" depart="707.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1085" type="standard" depart="707.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1086" type="standard" depart="708.01" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1087" type="standard" depart="710.77" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1088" type="standard" depart="711.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1089" type="standard" depart="711.81" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1090" type="standard" depart="715.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1091" type="standard" depart="715.62" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1092" type="standard" depart="716.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1093" type="standard" depart="716.66" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1094" type="standard" depart="717.65" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1095" type="standard" depart="718.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1096" type="standard" depart="718.57" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1097" type="standard" depart="718.71" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1098" type="standard" depart="721.67" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1099" type="standard" depart="722.05" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1100" type="standard" depart="722.27" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1101" type="standard" depart="722.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1102" type="standard" depart="722.59" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1103" type="standard" depart="722.85" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1104" type="standard" depart="723.45" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1105" type="standard" depart="723.66" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1106" type="standard" depart="723.70" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1107" type="standard" depart="724.57" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1108" type="standard" depart="725.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1109" type="standard" depart="727.80" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1110" type="standard" depart="729.20" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1111" type="standard" depart="729.30" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1112" type="standard" depart="730.77" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1113" type="standard" depart="732.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1114" type="standard" depart="732.16" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1115" type="standard" depart="733.40" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1116" type="standard" depart="735.63" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1117" type="standard" depart="736.13" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1118" type="standard" depart="736.32" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1119" type="standard" depart="736.71" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1120" type="standard" depart="736.75" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1121" type="standard" depart="739.36" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1122" type="standard" depart="740.22" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1123" type="standard" depart="741.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1124" type="standard" depart="742.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1125" type="standard" depart="743.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1126" type="standard" depart="743.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1127" type="standard" depart="747.06" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1128" type="standard" depart="747.09" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1129" type="standard" depart="747.58" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1130" type="standard" depart="747.92" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1131" type="standard" depart="748.52" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1132" type="standard" depart="749.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1133" type="standard" depart="750.29" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1134" type="standard" depart="750.30" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1135" type="standard" depart="750.31" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1136" type="standard" depart="752.63" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1137" type="standard" depart="754.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1138" type="standard" depart="756.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1139" type="standard" depart="756.87" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1140" type="standard" depart="756.87" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1141" type="standard" depart="757.51" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1142" type="standard" depart="757.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1143" type="standard" depart="757.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1144" type="standard" depart="759.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1145" type="standard" depart="759.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1146" type="standard" depart="760.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1147" type="standard" depart="760.74" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1148" type="standard" depart="760.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1149" type="standard" depart="761.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1150" type="standard" depart="764.69" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1151" type="standard" depart="768.82" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1152" type="standard" depart="768.94" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1153" type="standard" depart="768.95" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1154" type="standard" depart="769.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1155" type="standard" depart="769.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1156" type="standard" depart="770.49" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1157" type="standard" depart="770.53" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1158" type="standard" depart="770.73" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1159" type="standard" depart="771.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1160" type="standard" depart="771.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1161" type="standard" depart="771.79" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1162" type="standard" depart="771.91" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1163" type="standard" depart="772.70" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1164" type="standard" depart="773.69" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1165" type="standard" depart="774.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1166" type="standard" depart="774.39" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1167" type="standard" depart="774.67" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1168" type="standard" depart="774.68" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1169" type="standard" depart="776.61" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1170" type="standard" depart="779.83" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1171" type="standard" depart="780.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1172" type="standard" depart="781.93" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1173" type="standard" depart="782.90" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1174" type="standard" depart="783.19" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1175" type="standard" depart="784.91" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1176" type="standard" depart="785.18" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1177" type="standard" depart="785.62" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1178" type="standard" depart="786.03" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1179" type="standard" depart="786.33" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1180" type="standard" depart="787.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1181" type="standard" depart="788.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1182" type="standard" depart="789.42" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1183" type="standard" depart="790.03" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1184" type="standard" depart="790.44" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1185" type="standard" depart="791.70" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_1186" type="standard" depart="791.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1187" type="standard" depart="792.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1188" type="standard" depart="792.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1189" type="standard" depart="793.99" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1190" type="standard" depart="794.04" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1191" type="standard" depart="794.21" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1192" type="standard" depart="795.61" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1193" type="standard" depart="796.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1194" type="standard" depart="796.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1195" type="standard" depart="796.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1196" type="standard" depart="797.12" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1197" type="standard" depart="798.22" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1198" type="standard" depart="798.27" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1199" type="standard" depart="798.58" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1200" type="standard" depart="798.60" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1201" type="standard" depart="799.88" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1202" type="standard" depart="800.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1203" type="standard" depart="800.93" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1204" type="standard" depart="801.91" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1205" type="standard" depart="802.83" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1206" type="standard" depart="802.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1207" type="standard" depart="803.22" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1208" type="standard" depart="806.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1209" type="standard" depart="807.28" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1210" type="standard" depart="807.28" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1211" type="standard" depart="808.27" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1212" type="standard" depart="808.28" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1213" type="standard" depart="809.08" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1214" type="standard" depart="809.39" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1215" type="standard" depart="809.86" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1216" type="standard" depart="810.34" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1217" type="standard" depart="811.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1218" type="standard" depart="811.50" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1219" type="standard" depart="812.71" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1220" type="standard" depart="815.61" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1221" type="standard" depart="816.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1222" type="standard" depart="817.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1223" type="standard" depart="817.45" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1224" type="standard" depart="817.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1225" type="standard" depart="822.12" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1226" type="standard" depart="822.12" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1227" type="standard" depart="822.43" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1228" type="standard" depart="822.85" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1229" type="standard" depart="823.77" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1230" type="standard" depart="823.87" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1231" type="standard" depart="823.87" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1232" type="standard" depart="823.94" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1233" type="standard" depart="824.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1234" type="standard" depart="824.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1235" type="standard" depart="825.41" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1236" type="standard" depart="825.75" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1237" type="standard" depart="826.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1238" type="standard" depart="827.80" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1239" type="standard" depart="827.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1240" type="standard" depart="829.95" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1241" type="standard" depart="830.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1242" type="standard" depart="830.15" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1243" type="standard" depart="830.86" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1244" type="standard" depart="831.27" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1245" type="standard" depart="832.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1246" type="standard" depart="832.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1247" type="standard" depart="833.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1248" type="standard" depart="833.74" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1249" type="standard" depart="833.94" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1250" type="standard" depart="834.02" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1251" type="standard" depart="834.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1252" type="standard" depart="834.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1253" type="standard" depart="834.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1254" type="standard" depart="834.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1255" type="standard" depart="834.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1256" type="standard" depart="834.59" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1257" type="standard" depart="834.59" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1258" type="standard" depart="835.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1259" type="standard" depart="837.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1260" type="standard" depart="837.61" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1261" type="standard" depart="839.19" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1262" type="standard" depart="839.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1263" type="standard" depart="840.36" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1264" type="standard" depart="841.66" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1265" type="standard" depart="841.66" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1266" type="standard" depart="842.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1267" type="standard" depart="843.60" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1268" type="standard" depart="844.66" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1269" type="standard" depart="844.82" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1270" type="standard" depart="845.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1271" type="standard" depart="845.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1272" type="standard" depart="845.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1273" type="standard" depart="845.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1274" type="standard" depart="846.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1275" type="standard" depart="847.09" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1276" type="standard" depart="848.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1277" type="standard" depart="848.63" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1278" type="standard" depart="848.63" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1279" type="standard" depart="848.65" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1280" type="standard" depart="848.65" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1281" type="standard" depart="849.17" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1282" type="standard" depart="849.30" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1283" type="standard" depart="850.25" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1284" type="standard" depart="850.51" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1285" type="standard" depart="850.60" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1286" type="standard" depart="850.77" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1287" type="standard" depart="851.49" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1288" type="standard" depart="851.65" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1289" type="standard" depart="852.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1290" type="standard" depart="852.63" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1291" type="standard" depart="852.65" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1292" type="standard" depart="852.67" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1293" type="standard" depart="852.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1294" type="standard" depart="854.57" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1295" type="standard" depart="856.88" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1296" type="standard" depart="858.99" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1297" type="standard" depart="859.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1298" type="standard" depart="859.23" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1299" type="standard" depart="860.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1300" type="standard" depart="860.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1301" type="standard" depart="865.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1302" type="standard" depart="865.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1303" type="standard" depart="865.73" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1304" type="standard" depart="866.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1305" type="standard" depart="866.13" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1306" type="standard" depart="867.27" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1307" type="standard" depart="867.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1308" type="standard" depart="868.75" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1309" type="standard" depart="871.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1310" type="standard" depart="871.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1311" type="standard" depart="871.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1312" type="standard" depart="872.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1313" type="standard" depart="873.08" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1314" type="standard" depart="873.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1315" type="standard" depart="873.80" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1316" type="standard" depart="873.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1317" type="standard" depart="874.34" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1318" type="standard" depart="877.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1319" type="standard" depart="878.37" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1320" type="standard" depart="879.19" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1321" type="standard" depart="879.46" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1322" type="standard" depart="879.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1323" type="standard" depart="880.28" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1324" type="standard" depart="886.33" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1325" type="standard" depart="887.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1326" type="standard" depart="887.61" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1327" type="standard" depart="888.29" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1328" type="standard" depart="888.94" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1329" type="standard" depart="889.28" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1330" type="standard" depart="889.29" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1331" type="standard" depart="889.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1332" type="standard" depart="889.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1333" type="standard" depart="889.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1334" type="standard" depart="890.80" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1335" type="standard" depart="890.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1336" type="standard" depart="890.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1337" type="standard" depart="890.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1338" type="standard" depart="891.19" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1339" type="standard" depart="891.59" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1340" type="standard" depart="891.93" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1341" type="standard" depart="891.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1342" type="standard" depart="891.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1343" type="standard" depart="892.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1344" type="standard" depart="892.09" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1345" type="standard" depart="892.16" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1346" type="standard" depart="892.67" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1347" type="standard" depart="895.98" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1348" type="standard" depart="895.99" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1349" type="standard" depart="896.01" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1350" type="standard" depart="896.67" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1351" type="standard" depart="896.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1352" type="standard" depart="896.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1353" type="standard" depart="897.01" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1354" type="standard" depart="897.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1355" type="standard" depart="897.38" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1356" type="standard" depart="897.42" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1357" type="standard" depart="898.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1358" type="standard" depart="898.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1359" type="standard" depart="898.74" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1360" type="standard" depart="900.05" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1361" type="standard" depart="900.65" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1362" type="standard" depart="900.65" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1363" type="standard" depart="901.21" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1364" type="standard" depart="901.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1365" type="standard" depart="901.87" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1366" type="standard" depart="902.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1367" type="standard" depart="905.08" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1368" type="standard" depart="905.09" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1369" type="standard" depart="905.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1370" type="standard" depart="907.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1371" type="standard" depart="907.88" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1372" type="standard" depart="908.14" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1373" type="standard" depart="908.33" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1374" type="standard" depart="908.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1375" type="standard" depart="908.51" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1376" type="standard" depart="908.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1377" type="standard" depart="909.55" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1378" type="standard" depart="909.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1379" type="standard" depart="909.84" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1380" type="standard" depart="910.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1381" type="standard" depart="911.30" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1382" type="standard" depart="911.37" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1383" type="standard" depart="911.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1384" type="standard" depart="912.10" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_1385" type="standard" depart="915.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1386" type="standard" depart="915.84" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1387" type="standard" depart="920.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1388" type="standard" depart="920.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1389" type="standard" depart="920.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1390" type="standard" depart="921.23" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1391" type="standard" depart="921.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1392" type="standard" depart="921.71" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1393" type="standard" depart="921.74" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1394" type="standard" depart="922.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1395" type="standard" depart="923.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1396" type="standard" depart="924.44" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1397" type="standard" depart="924.46" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1398" type="standard" depart="924.51" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_1399" type="standard" depart="925.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1400" type="standard" depart="925.15" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1401" type="standard" depart="925.52" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1402" type="standard" depart="925.87" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1403" type="standard" depart="926.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1404" type="standard" depart="926.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1405" type="standard" depart="927.37" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1406" type="standard" depart="927.38" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1407" type="standard" depart="927.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1408" type="standard" depart="929.98" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1409" type="standard" depart="932.27" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1410" type="standard" depart="932.28" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1411" type="standard" depart="932.83" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1412" type="standard" depart="932.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1413" type="standard" depart="933.26" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1414" type="standard" depart="933.89" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1415" type="standard" depart="934.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1416" type="standard" depart="935.07" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1417" type="standard" depart="935.07" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1418" type="standard" depart="935.63" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1419" type="standard" depart="937.81" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1420" type="standard" depart="938.13" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1421" type="standard" depart="938.18" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1422" type="standard" depart="938.72" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1423" type="standard" depart="939.88" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1424" type="standard" depart="941.04" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1425" type="standard" depart="942.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1426" type="standard" depart="942.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1427" type="standard" depart="948.10" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1428" type="standard" depart="948.52" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1429" type="standard" depart="949.43" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1430" type="standard" depart="951.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1431" type="standard" depart="953.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1432" type="standard" depart="954.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1433" type="standard" depart="954.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1434" type="standard" depart="957.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1435" type="standard" depart="958.22" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1436" type="standard" depart="962.58" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1437" type="standard" depart="963.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1438" type="standard" depart="963.70" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1439" type="standard" depart="968.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1440" type="standard" depart="968.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1441" type="standard" depart="970.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1442" type="standard" depart="971.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1443" type="standard" depart="972.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1444" type="standard" depart="972.99" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1445" type="standard" depart="975.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1446" type="standard" depart="975.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1447" type="standard" depart="978.70" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1448" type="standard" depart="979.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1449" type="standard" depart="979.64" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1450" type="standard" depart="981.57" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1451" type="standard" depart="983.09" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1452" type="standard" depart="984.20" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1453" type="standard" depart="984.21" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1454" type="standard" depart="985.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1455" type="standard" depart="986.37" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1456" type="standard" depart="986.67" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1457" type="standard" depart="987.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1458" type="standard" depart="988.76" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1459" type="standard" depart="988.81" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1460" type="standard" depart="990.54" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1461" type="standard" depart="990.60" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1462" type="standard" depart="990.64" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1463" type="standard" depart="991.23" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1464" type="standard" depart="992.06" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1465" type="standard" depart="992.29" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1466" type="standard" depart="992.50" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1467" type="standard" depart="992.60" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1468" type="standard" depart="992.86" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1469" type="standard" depart="993.86" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1470" type="standard" depart="994.34" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1471" type="standard" depart="994.39" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1472" type="standard" depart="995.67" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1473" type="standard" depart="995.69" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1474" type="standard" depart="995.69" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1475" type="standard" depart="996.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1476" type="standard" depart="996.40" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1477" type="standard" depart="996.81" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1478" type="standard" depart="997.77" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1479" type="standard" depart="998.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1480" type="standard" depart="998.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1481" type="standard" depart="999.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1482" type="standard" depart="999.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1483" type="standard" depart="1004.52" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1484" type="standard" depart="1004.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1485" type="standard" depart="1004.76" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1486" type="standard" depart="1007.43" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1487" type="standard" depart="1008.41" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1488" type="standard" depart="1009.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1489" type="standard" depart="1010.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1490" type="standard" depart="1010.14" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1491" type="standard" depart="1010.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1492" type="standard" depart="1011.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1493" type="standard" depart="1013.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1494" type="standard" depart="1013.27" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1495" type="standard" depart="1013.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1496" type="standard" depart="1015.36" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1497" type="standard" depart="1015.36" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1498" type="standard" depart="1015.36" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1499" type="standard" depart="1015.44" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1500" type="standard" depart="1017.02" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1501" type="standard" depart="1017.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1502" type="standard" depart="1018.54" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1503" type="standard" depart="1018.73" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1504" type="standard" depart="1018.73" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1505" type="standard" depart="1018.73" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1506" type="standard" depart="1019.01" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1507" type="standard" depart="1019.02" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1508" type="standard" depart="1019.94" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1509" type="standard" depart="1019.98" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1510" type="standard" depart="1020.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1511" type="standard" depart="1020.13" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1512" type="standard" depart="1020.83" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1513" type="standard" depart="1020.84" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1514" type="standard" depart="1020.88" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1515" type="standard" depart="1020.91" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1516" type="standard" depart="1020.91" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1517" type="standard" depart="1022.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1518" type="standard" depart="1022.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1519" type="standard" depart="1022.15" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1520" type="standard" depart="1023.07" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1521" type="standard" depart="1023.14" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1522" type="standard" depart="1023.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1523" type="standard" depart="1024.21" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1524" type="standard" depart="1024.22" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1525" type="standard" depart="1024.66" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1526" type="standard" depart="1024.81" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1527" type="standard" depart="1027.80" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1528" type="standard" depart="1027.82" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1529" type="standard" depart="1027.94" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1530" type="standard" depart="1028.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1531" type="standard" depart="1028.80" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1532" type="standard" depart="1030.58" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1533" type="standard" depart="1035.82" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1534" type="standard" depart="1036.17" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1535" type="standard" depart="1036.65" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1536" type="standard" depart="1036.83" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1537" type="standard" depart="1037.86" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1538" type="standard" depart="1039.65" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1539" type="standard" depart="1041.98" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1540" type="standard" depart="1042.70" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1541" type="standard" depart="1042.70" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1542" type="standard" depart="1044.23" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1543" type="standard" depart="1044.93" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1544" type="standard" depart="1046.22" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1545" type="standard" depart="1046.25" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1546" type="standard" depart="1051.29" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_1547" type="standard" depart="1051.32" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1548" type="standard" depart="1053.61" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1549" type="standard" depart="1054.97" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1550" type="standard" depart="1056.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1551" type="standard" depart="1056.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1552" type="standard" depart="1058.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1553" type="standard" depart="1061.44" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1554" type="standard" depart="1061.77" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1555" type="standard" depart="1064.63" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1556" type="standard" depart="1065.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1557" type="standard" depart="1066.22" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1558" type="standard" depart="1069.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1559" type="standard" depart="1069.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1560" type="standard" depart="1074.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1561" type="standard" depart="1075.07" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1562" type="standard" depart="1080.21" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1563" type="standard" depart="1081.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1564" type="standard" depart="1081.28" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1565" type="standard" depart="1081.81" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1566" type="standard" depart="1083.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1567" type="standard" depart="1083.38" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1568" type="standard" depart="1083.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1569" type="standard" depart="1083.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1570" type="standard" depart="1083.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1571" type="standard" depart="1085.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1572" type="standard" depart="1085.92" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1573" type="standard" depart="1088.30" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1574" type="standard" depart="1089.49" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1575" type="standard" depart="1090.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1576" type="standard" depart="1093.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1577" type="standard" depart="1096.08" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1578" type="standard" depart="1096.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1579" type="standard" depart="1096.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1580" type="standard" depart="1098.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1581" type="standard" depart="1099.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1582" type="standard" depart="1099.88" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1583" type="standard" depart="1100.08" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1584" type="standard" depart="1102.26" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1585" type="standard" depart="1102.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1586" type="standard" depart="1102.78" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1587" type="standard" depart="1103.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1588" type="standard" depart="1104.70" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1589" type="standard" depart="1104.71" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1590" type="standard" depart="1104.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1591" type="standard" depart="1105.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1592" type="standard" depart="1105.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1593" type="standard" depart="1109.71" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1594" type="standard" depart="1110.20" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1595" type="standard" depart="1110.33" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1596" type="standard" depart="1110.37" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1597" type="standard" depart="1112.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1598" type="standard" depart="1113.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1599" type="standard" depart="1113.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1600" type="standard" depart="1113.48" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1601" type="standard" depart="1113.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1602" type="standard" depart="1113.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1603" type="standard" depart="1114.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1604" type="standard" depart="1115.32" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1605" type="standard" depart="1115.40" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1606" type="standard" depart="1117.02" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1607" type="standard" depart="1117.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1608" type="standard" depart="1119.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1609" type="standard" depart="1120.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1610" type="standard" depart="1124.83" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1611" type="standard" depart="1125.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1612" type="standard" depart="1125.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1613" type="standard" depart="1126.43" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1614" type="standard" depart="1126.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1615" type="standard" depart="1126.55" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1616" type="standard" depart="1126.80" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1617" type="standard" depart="1126.94" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1618" type="standard" depart="1127.12" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1619" type="standard" depart="1128.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1620" type="standard" depart="1132.33" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1621" type="standard" depart="1132.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1622" type="standard" depart="1134.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1623" type="standard" depart="1134.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1624" type="standard" depart="1134.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1625" type="standard" depart="1134.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1626" type="standard" depart="1135.26" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1627" type="standard" depart="1135.38" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1628" type="standard" depart="1137.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1629" type="standard" depart="1137.74" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1630" type="standard" depart="1138.71" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1631" type="standard" depart="1138.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1632" type="standard" depart="1138.97" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1633" type="standard" depart="1139.60" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1634" type="standard" depart="1139.73" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1635" type="standard" depart="1139.73" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1636" type="standard" depart="1140.56" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1637" type="standard" depart="1140.61" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1638" type="standard" depart="1140.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1639" type="standard" depart="1142.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1640" type="standard" depart="1144.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1641" type="standard" depart="1145.61" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_1642" type="standard" depart="1145.62" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1643" type="standard" depart="1146.04" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1644" type="standard" depart="1146.20" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1645" type="standard" depart="1146.62" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1646" type="standard" depart="1146.78" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1647" type="standard" depart="1146.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1648" type="standard" depart="1147.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1649" type="standard" depart="1148.68" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1650" type="standard" depart="1148.74" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1651" type="standard" depart="1149.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1652" type="standard" depart="1149.55" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1653" type="standard" depart="1149.84" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1654" type="standard" depart="1149.87" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1655" type="standard" depart="1150.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1656" type="standard" depart="1152.37" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1657" type="standard" depart="1152.37" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1658" type="standard" depart="1152.54" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1659" type="standard" depart="1152.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1660" type="standard" depart="1153.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1661" type="standard" depart="1153.12" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1662" type="standard" depart="1153.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1663" type="standard" depart="1153.24" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1664" type="standard" depart="1154.62" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1665" type="standard" depart="1154.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1666" type="standard" depart="1154.94" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1667" type="standard" depart="1157.17" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1668" type="standard" depart="1157.30" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1669" type="standard" depart="1157.38" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1670" type="standard" depart="1157.49" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1671" type="standard" depart="1157.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1672" type="standard" depart="1158.33" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1673" type="standard" depart="1158.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1674" type="standard" depart="1159.01" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1675" type="standard" depart="1160.68" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_1676" type="standard" depart="1160.71" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1677" type="standard" depart="1160.74" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1678" type="standard" depart="1160.78" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1679" type="standard" depart="1161.23" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1680" type="standard" depart="1163.35" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1681" type="standard" depart="1163.37" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1682" type="standard" depart="1163.54" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1683" type="standard" depart="1163.80" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1684" type="standard" depart="1163.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1685" type="standard" depart="1165.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1686" type="standard" depart="1165.09" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1687" type="standard" depart="1165.20" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1688" type="standard" depart="1165.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1689" type="standard" depart="1165.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1690" type="standard" depart="1166.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1691" type="standard" depart="1166.31" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1692" type="standard" depart="1168.59" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1693" type="standard" depart="1168.95" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1694" type="standard" depart="1170.32" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1695" type="standard" depart="1170.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1696" type="standard" depart="1173.94" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1697" type="standard" depart="1177.22" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1698" type="standard" depart="1177.30" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1699" type="standard" depart="1178.37" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1700" type="standard" depart="1178.58" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1701" type="standard" depart="1180.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1702" type="standard" depart="1181.87" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1703" type="standard" depart="1181.91" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1704" type="standard" depart="1181.91" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1705" type="standard" depart="1182.31" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1706" type="standard" depart="1182.37" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1707" type="standard" depart="1183.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1708" type="standard" depart="1183.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1709" type="standard" depart="1183.56" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1710" type="standard" depart="1184.28" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1711" type="standard" depart="1184.72" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1712" type="standard" depart="1184.75" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1713" type="standard" depart="1185.26" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1714" type="standard" depart="1185.40" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1715" type="standard" depart="1186.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1716" type="standard" depart="1186.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1717" type="standard" depart="1187.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1718" type="standard" depart="1190.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1719" type="standard" depart="1190.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1720" type="standard" depart="1190.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1721" type="standard" depart="1191.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1722" type="standard" depart="1191.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1723" type="standard" depart="1192.35" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1724" type="standard" depart="1192.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1725" type="standard" depart="1192.86" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1726" type="standard" depart="1193.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1727" type="standard" depart="1194.25" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1728" type="standard" depart="1194.84" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1729" type="standard" depart="1195.37" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1730" type="standard" depart="1195.84" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1731" type="standard" depart="1196.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1732" type="standard" depart="1196.57" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1733" type="standard" depart="1196.59" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1734" type="standard" depart="1196.59" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1735" type="standard" depart="1196.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1736" type="standard" depart="1197.27" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1737" type="standard" depart="1197.35" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1738" type="standard" depart="1197.38" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1739" type="standard" depart="1197.60" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1740" type="standard" depart="1198.13" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1741" type="standard" depart="1198.13" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1742" type="standard" depart="1198.82" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1743" type="standard" depart="1199.60" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1744" type="standard" depart="1199.76" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1745" type="standard" depart="1199.88" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1746" type="standard" depart="1199.96" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1747" type="standard" depart="1200.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1748" type="standard" depart="1200.19" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1749" type="standard" depart="1200.71" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1750" type="standard" depart="1200.71" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1751" type="standard" depart="1200.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1752" type="standard" depart="1201.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1753" type="standard" depart="1203.17" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1754" type="standard" depart="1203.66" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1755" type="standard" depart="1203.95" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1756" type="standard" depart="1203.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1757" type="standard" depart="1207.82" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1758" type="standard" depart="1209.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1759" type="standard" depart="1213.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1760" type="standard" depart="1214.23" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1761" type="standard" depart="1214.29" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1762" type="standard" depart="1214.51" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1763" type="standard" depart="1216.38" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1764" type="standard" depart="1220.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1765" type="standard" depart="1223.84" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1766" type="standard" depart="1224.02" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1767" type="standard" depart="1224.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1768" type="standard" depart="1224.44" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1769" type="standard" depart="1224.86" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1770" type="standard" depart="1225.03" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1771" type="standard" depart="1226.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1772" type="standard" depart="1227.48" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1773" type="standard" depart="1227.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1774" type="standard" depart="1228.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1775" type="standard" depart="1228.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1776" type="standard" depart="1229.13" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1777" type="standard" depart="1229.15" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1778" type="standard" depart="1229.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1779" type="standard" depart="1229.61" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1780" type="standard" depart="1230.04" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1781" type="standard" depart="1230.14" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1782" type="standard" depart="1231.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1783" type="standard" depart="1232.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1784" type="standard" depart="1233.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1785" type="standard" depart="1233.66" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1786" type="standard" depart="1234.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1787" type="standard" depart="1236.07" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1788" type="standard" depart="1236.43" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1789" type="standard" depart="1236.68" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1790" type="standard" depart="1238.47" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1791" type="standard" depart="1238.78" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1792" type="standard" depart="1239.68" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1793" type="standard" depart="1239.68" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1794" type="standard" depart="1241.01" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1795" type="standard" depart="1241.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1796" type="standard" depart="1243.81" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1797" type="standard" depart="1247.61" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1798" type="standard" depart="1249.07" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1799" type="standard" depart="1250.45" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1800" type="standard" depart="1250.46" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1801" type="standard" depart="1251.47" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1802" type="standard" depart="1251.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1803" type="standard" depart="1257.19" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1804" type="standard" depart="1258.86" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1805" type="standard" depart="1259.03" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1806" type="standard" depart="1262.03" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1807" type="standard" depart="1264.37" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1808" type="standard" depart="1264.37" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1809" type="standard" depart="1264.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1810" type="standard" depart="1265.14" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1811" type="standard" depart="1265.17" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1812" type="standard" depart="1267.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1813" type="standard" depart="1267.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1814" type="standard" depart="1267.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1815" type="standard" depart="1267.41" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1816" type="standard" depart="1268.23" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1817" type="standard" depart="1268.28" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1818" type="standard" depart="1268.34" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1819" type="standard" depart="1268.34" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1820" type="standard" depart="1268.81" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1821" type="standard" depart="1269.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1822" type="standard" depart="1271.62" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1823" type="standard" depart="1271.83" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1824" type="standard" depart="1271.98" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1825" type="standard" depart="1272.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1826" type="standard" depart="1275.10" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1827" type="standard" depart="1275.34" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1828" type="standard" depart="1275.38" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1829" type="standard" depart="1276.52" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1830" type="standard" depart="1276.79" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1831" type="standard" depart="1276.80" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1832" type="standard" depart="1277.10" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1833" type="standard" depart="1285.16" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1834" type="standard" depart="1286.18" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1835" type="standard" depart="1286.31" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1836" type="standard" depart="1286.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1837" type="standard" depart="1288.40" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1838" type="standard" depart="1290.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1839" type="standard" depart="1290.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1840" type="standard" depart="1291.18" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1841" type="standard" depart="1291.19" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1842" type="standard" depart="1291.84" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1843" type="standard" depart="1292.23" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1844" type="standard" depart="1292.91" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1845" type="standard" depart="1293.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1846" type="standard" depart="1293.58" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1847" type="standard" depart="1293.58" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1848" type="standard" depart="1293.68" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1849" type="standard" depart="1293.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1850" type="standard" depart="1294.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1851" type="standard" depart="1295.09" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1852" type="standard" depart="1296.79" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1853" type="standard" depart="1298.25" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1854" type="standard" depart="1298.34" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1855" type="standard" depart="1298.45" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1856" type="standard" depart="1300.77" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1857" type="standard" depart="1301.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1858" type="standard" depart="1302.36" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1859" type="standard" depart="1302.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1860" type="standard" depart="1302.39" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1861" type="standard" depart="1302.59" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1862" type="standard" depart="1303.18" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1863" type="standard" depart="1304.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1864" type="standard" depart="1304.29" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1865" type="standard" depart="1304.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1866" type="standard" depart="1304.45" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1867" type="standard" depart="1306.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1868" type="standard" depart="1306.47" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1869" type="standard" depart="1308.42" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_1870" type="standard" depart="1309.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1871" type="standard" depart="1310.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1872" type="standard" depart="1313.73" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1873" type="standard" depart="1316.21" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1874" type="standard" depart="1316.58" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1875" type="standard" depart="1317.44" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1876" type="standard" depart="1317.47" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1877" type="standard" depart="1317.52" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1878" type="standard" depart="1318.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1879" type="standard" depart="1318.92" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1880" type="standard" depart="1319.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1881" type="standard" depart="1320.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1882" type="standard" depart="1321.87" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1883" type="standard" depart="1321.88" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1884" type="standard" depart="1322.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1885" type="standard" depart="1322.38" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1886" type="standard" depart="1329.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1887" type="standard" depart="1329.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1888" type="standard" depart="1330.31" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1889" type="standard" depart="1330.33" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1890" type="standard" depart="1332.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1891" type="standard" depart="1333.28" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1892" type="standard" depart="1333.78" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1893" type="standard" depart="1334.92" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1894" type="standard" depart="1335.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1895" type="standard" depart="1335.67" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1896" type="standard" depart="1335.85" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1897" type="standard" depart="1336.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1898" type="standard" depart="1339.45" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1899" type="standard" depart="1339.75" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1900" type="standard" depart="1339.87" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1901" type="standard" depart="1340.27" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1902" type="standard" depart="1341.62" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1903" type="standard" depart="1341.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1904" type="standard" depart="1341.78" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1905" type="standard" depart="1342.11" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1906" type="standard" depart="1342.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1907" type="standard" depart="1343.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1908" type="standard" depart="1343.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1909" type="standard" depart="1343.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1910" type="standard" depart="1343.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1911" type="standard" depart="1345.16" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1912" type="standard" depart="1346.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1913" type="standard" depart="1347.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1914" type="standard" depart="1349.83" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1915" type="standard" depart="1350.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1916" type="standard" depart="1350.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1917" type="standard" depart="1355.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1918" type="standard" depart="1359.58" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1919" type="standard" depart="1359.68" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1920" type="standard" depart="1359.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1921" type="standard" depart="1360.16" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1922" type="standard" depart="1362.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1923" type="standard" depart="1362.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1924" type="standard" depart="1362.60" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1925" type="standard" depart="1362.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1926" type="standard" depart="1362.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1927" type="standard" depart="1362.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1928" type="standard" depart="1369.53" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1929" type="standard" depart="1369.93" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1930" type="standard" depart="1372.51" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1931" type="standard" depart="1372.62" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1932" type="standard" depart="1372.71" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1933" type="standard" depart="1373.04" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1934" type="standard" depart="1375.24" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1935" type="standard" depart="1375.42" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1936" type="standard" depart="1375.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1937" type="standard" depart="1375.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1938" type="standard" depart="1375.85" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1939" type="standard" depart="1376.62" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1940" type="standard" depart="1376.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1941" type="standard" depart="1376.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1942" type="standard" depart="1377.39" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1943" type="standard" depart="1378.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1944" type="standard" depart="1381.41" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1945" type="standard" depart="1382.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1946" type="standard" depart="1382.88" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1947" type="standard" depart="1383.11" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1948" type="standard" depart="1383.45" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1949" type="standard" depart="1384.02" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1950" type="standard" depart="1384.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1951" type="standard" depart="1385.11" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1952" type="standard" depart="1385.11" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1953" type="standard" depart="1386.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1954" type="standard" depart="1386.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1955" type="standard" depart="1387.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1956" type="standard" depart="1387.60" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1957" type="standard" depart="1389.30" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1958" type="standard" depart="1390.05" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1959" type="standard" depart="1390.86" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1960" type="standard" depart="1392.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1961" type="standard" depart="1393.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1962" type="standard" depart="1397.51" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1963" type="standard" depart="1397.64" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1964" type="standard" depart="1399.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1965" type="standard" depart="1400.19" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1966" type="standard" depart="1401.16" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1967" type="standard" depart="1403.13" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1968" type="standard" depart="1404.07" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1969" type="standard" depart="1405.74" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1970" type="standard" depart="1408.53" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1971" type="standard" depart="1408.83" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1972" type="standard" depart="1408.88" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1973" type="standard" depart="1410.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1974" type="standard" depart="1412.97" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1975" type="standard" depart="1413.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1976" type="standard" depart="1414.07" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1977" type="standard" depart="1414.12" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1978" type="standard" depart="1414.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1979" type="standard" depart="1414.84" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1980" type="standard" depart="1415.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1981" type="standard" depart="1415.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1982" type="standard" depart="1415.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1983" type="standard" depart="1416.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1984" type="standard" depart="1416.81" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1985" type="standard" depart="1416.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1986" type="standard" depart="1416.97" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1987" type="standard" depart="1417.71" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1988" type="standard" depart="1418.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1989" type="standard" depart="1425.72" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1990" type="standard" depart="1425.72" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1991" type="standard" depart="1426.65" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1992" type="standard" depart="1427.44" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1993" type="standard" depart="1428.16" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1994" type="standard" depart="1429.03" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1995" type="standard" depart="1430.16" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1996" type="standard" depart="1430.96" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1997" type="standard" depart="1432.33" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1998" type="standard" depart="1433.97" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1999" type="standard" depart="1434.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2000" type="standard" depart="1436.60" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2001" type="standard" depart="1441.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2002" type="standard" depart="1444.54" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2003" type="standard" depart="1444.54" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2004" type="standard" depart="1444.62" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2005" type="standard" depart="1445.30" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2006" type="standard" depart="1445.36" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2007" type="standard" depart="1448.29" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2008" type="standard" depart="1448.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2009" type="standard" depart="1448.84" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2010" type="standard" depart="1449.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2011" type="standard" depart="1449.82" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2012" type="standard" depart="1453.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2013" type="standard" depart="1455.13" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2014" type="standard" depart="1456.11" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2015" type="standard" depart="1457.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2016" type="standard" depart="1457.97" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2017" type="standard" depart="1458.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2018" type="standard" depart="1459.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2019" type="standard" depart="1459.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2020" type="standard" depart="1459.73" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2021" type="standard" depart="1459.73" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2022" type="standard" depart="1460.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2023" type="standard" depart="1460.08" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2024" type="standard" depart="1460.09" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2025" type="standard" depart="1460.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2026" type="standard" depart="1460.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2027" type="standard" depart="1460.61" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2028" type="standard" depart="1460.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2029" type="standard" depart="1461.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2030" type="standard" depart="1462.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2031" type="standard" depart="1462.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2032" type="standard" depart="1464.60" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2033" type="standard" depart="1464.69" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2034" type="standard" depart="1465.67" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2035" type="standard" depart="1466.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2036" type="standard" depart="1466.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2037" type="standard" depart="1467.49" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2038" type="standard" depart="1467.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2039" type="standard" depart="1468.04" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2040" type="standard" depart="1468.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2041" type="standard" depart="1468.52" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2042" type="standard" depart="1468.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2043" type="standard" depart="1469.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2044" type="standard" depart="1469.94" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2045" type="standard" depart="1471.38" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2046" type="standard" depart="1471.42" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2047" type="standard" depart="1471.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2048" type="standard" depart="1472.65" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2049" type="standard" depart="1473.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2050" type="standard" depart="1473.45" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2051" type="standard" depart="1475.81" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2052" type="standard" depart="1477.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2053" type="standard" depart="1477.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2054" type="standard" depart="1478.20" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2055" type="standard" depart="1478.98" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2056" type="standard" depart="1479.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2057" type="standard" depart="1479.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2058" type="standard" depart="1479.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2059" type="standard" depart="1479.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2060" type="standard" depart="1479.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2061" type="standard" depart="1479.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2062" type="standard" depart="1480.01" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2063" type="standard" depart="1480.58" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2064" type="standard" depart="1481.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2065" type="standard" depart="1481.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2066" type="standard" depart="1481.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2067" type="standard" depart="1482.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2068" type="standard" depart="1483.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2069" type="standard" depart="1484.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2070" type="standard" depart="1484.89" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2071" type="standard" depart="1485.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2072" type="standard" depart="1486.34" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2073" type="standard" depart="1486.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2074" type="standard" depart="1486.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2075" type="standard" depart="1486.56" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2076" type="standard" depart="1487.36" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2077" type="standard" depart="1487.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2078" type="standard" depart="1487.42" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2079" type="standard" depart="1487.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2080" type="standard" depart="1488.79" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2081" type="standard" depart="1490.12" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2082" type="standard" depart="1490.14" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2083" type="standard" depart="1493.48" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2084" type="standard" depart="1494.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2085" type="standard" depart="1494.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2086" type="standard" depart="1495.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2087" type="standard" depart="1496.09" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_2088" type="standard" depart="1496.10" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2089" type="standard" depart="1497.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2090" type="standard" depart="1497.11" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2091" type="standard" depart="1498.01" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2092" type="standard" depart="1498.26" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2093" type="standard" depart="1498.38" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2094" type="standard" depart="1498.82" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2095" type="standard" depart="1498.87" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2096" type="standard" depart="1498.97" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2097" type="standard" depart="1499.11" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2098" type="standard" depart="1499.15" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2099" type="standard" depart="1499.35" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2100" type="standard" depart="1499.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2101" type="standard" depart="1499.96" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2102" type="standard" depart="1499.96" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2103" type="standard" depart="1499.97" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2104" type="standard" depart="1500.00" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2105" type="standard" depart="1500.01" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2106" type="standard" depart="1500.03" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2107" type="standard" depart="1500.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2108" type="standard" depart="1500.32" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2109" type="standard" depart="1500.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2110" type="standard" depart="1500.99" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2111" type="standard" depart="1501.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2112" type="standard" depart="1505.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2113" type="standard" depart="1508.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2114" type="standard" depart="1508.58" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2115" type="standard" depart="1510.40" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2116" type="standard" depart="1511.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2117" type="standard" depart="1514.82" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2118" type="standard" depart="1515.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2119" type="standard" depart="1515.15" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2120" type="standard" depart="1515.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2121" type="standard" depart="1515.97" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2122" type="standard" depart="1516.84" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2123" type="standard" depart="1517.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2124" type="standard" depart="1517.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2125" type="standard" depart="1517.13" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2126" type="standard" depart="1517.14" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2127" type="standard" depart="1521.10" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2128" type="standard" depart="1521.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2129" type="standard" depart="1521.50" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2130" type="standard" depart="1521.64" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2131" type="standard" depart="1521.88" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2132" type="standard" depart="1521.99" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2133" type="standard" depart="1523.37" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2134" type="standard" depart="1523.37" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2135" type="standard" depart="1523.77" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2136" type="standard" depart="1525.55" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2137" type="standard" depart="1527.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2138" type="standard" depart="1532.47" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2139" type="standard" depart="1532.89" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2140" type="standard" depart="1533.19" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2141" type="standard" depart="1533.19" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2142" type="standard" depart="1534.11" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2143" type="standard" depart="1535.15" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2144" type="standard" depart="1535.86" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2145" type="standard" depart="1536.41" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2146" type="standard" depart="1544.79" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2147" type="standard" depart="1547.52" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2148" type="standard" depart="1548.03" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2149" type="standard" depart="1550.34" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2150" type="standard" depart="1553.38" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2151" type="standard" depart="1555.65" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2152" type="standard" depart="1558.69" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2153" type="standard" depart="1559.01" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2154" type="standard" depart="1559.93" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2155" type="standard" depart="1560.60" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2156" type="standard" depart="1561.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2157" type="standard" depart="1562.04" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2158" type="standard" depart="1563.35" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2159" type="standard" depart="1564.60" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2160" type="standard" depart="1565.04" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2161" type="standard" depart="1565.30" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2162" type="standard" depart="1565.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2163" type="standard" depart="1567.18" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2164" type="standard" depart="1569.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2165" type="standard" depart="1571.16" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2166" type="standard" depart="1571.78" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2167" type="standard" depart="1574.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2168" type="standard" depart="1575.03" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2169" type="standard" depart="1575.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2170" type="standard" depart="1576.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2171" type="standard" depart="1576.46" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2172" type="standard" depart="1576.55" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2173" type="standard" depart="1576.80" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2174" type="standard" depart="1579.19" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2175" type="standard" depart="1579.85" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2176" type="standard" depart="1581.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2177" type="standard" depart="1582.14" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2178" type="standard" depart="1582.95" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2179" type="standard" depart="1583.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2180" type="standard" depart="1583.71" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2181" type="standard" depart="1584.26" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2182" type="standard" depart="1584.52" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2183" type="standard" depart="1584.59" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2184" type="standard" depart="1585.65" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2185" type="standard" depart="1585.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2186" type="standard" depart="1586.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2187" type="standard" depart="1586.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2188" type="standard" depart="1586.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2189" type="standard" depart="1586.38" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2190" type="standard" depart="1588.00" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2191" type="standard" depart="1588.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2192" type="standard" depart="1589.85" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2193" type="standard" depart="1590.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2194" type="standard" depart="1592.80" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2195" type="standard" depart="1593.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2196" type="standard" depart="1593.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2197" type="standard" depart="1595.08" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2198" type="standard" depart="1595.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2199" type="standard" depart="1595.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2200" type="standard" depart="1597.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2201" type="standard" depart="1598.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2202" type="standard" depart="1599.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2203" type="standard" depart="1599.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2204" type="standard" depart="1600.21" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2205" type="standard" depart="1600.60" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2206" type="standard" depart="1605.02" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2207" type="standard" depart="1605.11" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2208" type="standard" depart="1605.12" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2209" type="standard" depart="1605.14" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2210" type="standard" depart="1606.79" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2211" type="standard" depart="1609.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2212" type="standard" depart="1609.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2213" type="standard" depart="1609.89" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2214" type="standard" depart="1609.94" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2215" type="standard" depart="1610.30" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2216" type="standard" depart="1612.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2217" type="standard" depart="1614.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2218" type="standard" depart="1614.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2219" type="standard" depart="1614.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2220" type="standard" depart="1615.20" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2221" type="standard" depart="1615.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2222" type="standard" depart="1616.22" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2223" type="standard" depart="1616.22" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2224" type="standard" depart="1617.15" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2225" type="standard" depart="1617.15" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2226" type="standard" depart="1618.70" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2227" type="standard" depart="1618.71" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2228" type="standard" depart="1618.77" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2229" type="standard" depart="1622.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2230" type="standard" depart="1624.05" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2231" type="standard" depart="1624.58" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2232" type="standard" depart="1628.05" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2233" type="standard" depart="1628.55" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2234" type="standard" depart="1628.63" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2235" type="standard" depart="1628.92" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2236" type="standard" depart="1628.93" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2237" type="standard" depart="1630.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2238" type="standard" depart="1631.02" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2239" type="standard" depart="1631.77" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2240" type="standard" depart="1631.84" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2241" type="standard" depart="1631.84" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2242" type="standard" depart="1632.17" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2243" type="standard" depart="1632.40" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2244" type="standard" depart="1633.77" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2245" type="standard" depart="1633.88" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_2246" type="standard" depart="1634.45" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2247" type="standard" depart="1634.84" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2248" type="standard" depart="1638.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2249" type="standard" depart="1638.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2250" type="standard" depart="1638.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2251" type="standard" depart="1638.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2252" type="standard" depart="1639.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2253" type="standard" depart="1640.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2254" type="standard" depart="1640.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2255" type="standard" depart="1640.67" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2256" type="standard" depart="1642.36" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2257" type="standard" depart="1642.78" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2258" type="standard" depart="1642.90" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2259" type="standard" depart="1643.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2260" type="standard" depart="1644.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2261" type="standard" depart="1645.19" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2262" type="standard" depart="1646.88" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2263" type="standard" depart="1647.81" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2264" type="standard" depart="1649.62" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2265" type="standard" depart="1651.59" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2266" type="standard" depart="1651.77" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2267" type="standard" depart="1652.96" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2268" type="standard" depart="1654.45" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2269" type="standard" depart="1654.45" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2270" type="standard" depart="1660.18" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2271" type="standard" depart="1660.18" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2272" type="standard" depart="1665.01" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2273" type="standard" depart="1665.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2274" type="standard" depart="1666.71" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2275" type="standard" depart="1667.26" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2276" type="standard" depart="1667.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2277" type="standard" depart="1667.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2278" type="standard" depart="1668.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2279" type="standard" depart="1669.41" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2280" type="standard" depart="1669.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2281" type="standard" depart="1670.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2282" type="standard" depart="1670.53" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2283" type="standard" depart="1670.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2284" type="standard" depart="1671.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2285" type="standard" depart="1671.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2286" type="standard" depart="1676.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2287" type="standard" depart="1677.20" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2288" type="standard" depart="1679.08" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2289" type="standard" depart="1679.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2290" type="standard" depart="1679.70" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2291" type="standard" depart="1680.96" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2292" type="standard" depart="1680.98" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2293" type="standard" depart="1681.30" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2294" type="standard" depart="1681.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2295" type="standard" depart="1684.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2296" type="standard" depart="1686.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2297" type="standard" depart="1687.94" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2298" type="standard" depart="1687.95" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2299" type="standard" depart="1688.03" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2300" type="standard" depart="1688.42" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2301" type="standard" depart="1688.78" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2302" type="standard" depart="1692.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2303" type="standard" depart="1692.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2304" type="standard" depart="1692.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2305" type="standard" depart="1694.83" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2306" type="standard" depart="1697.98" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2307" type="standard" depart="1697.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2308" type="standard" depart="1698.02" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2309" type="standard" depart="1698.05" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2310" type="standard" depart="1698.30" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2311" type="standard" depart="1698.38" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2312" type="standard" depart="1698.40" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2313" type="standard" depart="1698.40" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2314" type="standard" depart="1698.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2315" type="standard" depart="1699.10" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2316" type="standard" depart="1699.23" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2317" type="standard" depart="1699.36" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2318" type="standard" depart="1699.75" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2319" type="standard" depart="1701.08" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2320" type="standard" depart="1702.38" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2321" type="standard" depart="1702.98" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2322" type="standard" depart="1703.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2323" type="standard" depart="1703.32" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2324" type="standard" depart="1703.59" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2325" type="standard" depart="1703.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2326" type="standard" depart="1703.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2327" type="standard" depart="1708.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2328" type="standard" depart="1708.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2329" type="standard" depart="1708.62" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2330" type="standard" depart="1708.62" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2331" type="standard" depart="1708.62" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2332" type="standard" depart="1708.68" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2333" type="standard" depart="1709.82" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2334" type="standard" depart="1711.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2335" type="standard" depart="1711.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2336" type="standard" depart="1712.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2337" type="standard" depart="1713.67" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2338" type="standard" depart="1713.67" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2339" type="standard" depart="1714.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2340" type="standard" depart="1714.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2341" type="standard" depart="1715.02" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2342" type="standard" depart="1716.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2343" type="standard" depart="1717.15" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2344" type="standard" depart="1718.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2345" type="standard" depart="1720.05" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2346" type="standard" depart="1720.24" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2347" type="standard" depart="1721.18" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2348" type="standard" depart="1721.89" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2349" type="standard" depart="1722.50" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2350" type="standard" depart="1722.62" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2351" type="standard" depart="1722.68" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2352" type="standard" depart="1722.69" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2353" type="standard" depart="1723.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2354" type="standard" depart="1723.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2355" type="standard" depart="1724.86" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2356" type="standard" depart="1725.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2357" type="standard" depart="1727.52" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2358" type="standard" depart="1730.44" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2359" type="standard" depart="1731.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2360" type="standard" depart="1731.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2361" type="standard" depart="1734.71" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2362" type="standard" depart="1736.09" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2363" type="standard" depart="1737.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2364" type="standard" depart="1737.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2365" type="standard" depart="1738.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2366" type="standard" depart="1739.12" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2367" type="standard" depart="1740.11" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2368" type="standard" depart="1742.20" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2369" type="standard" depart="1742.43" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_2370" type="standard" depart="1745.29" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2371" type="standard" depart="1746.32" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2372" type="standard" depart="1747.21" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2373" type="standard" depart="1747.45" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2374" type="standard" depart="1747.98" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2375" type="standard" depart="1749.52" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2376" type="standard" depart="1749.60" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2377" type="standard" depart="1749.64" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2378" type="standard" depart="1749.81" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2379" type="standard" depart="1749.92" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2380" type="standard" depart="1751.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2381" type="standard" depart="1751.60" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2382" type="standard" depart="1751.79" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2383" type="standard" depart="1752.42" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2384" type="standard" depart="1752.50" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2385" type="standard" depart="1753.93" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2386" type="standard" depart="1754.46" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2387" type="standard" depart="1754.46" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2388" type="standard" depart="1759.21" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2389" type="standard" depart="1760.56" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2390" type="standard" depart="1760.95" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2391" type="standard" depart="1761.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2392" type="standard" depart="1761.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2393" type="standard" depart="1761.36" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2394" type="standard" depart="1761.36" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2395" type="standard" depart="1761.66" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2396" type="standard" depart="1761.76" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2397" type="standard" depart="1763.17" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2398" type="standard" depart="1763.35" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2399" type="standard" depart="1764.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2400" type="standard" depart="1764.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2401" type="standard" depart="1765.39" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2402" type="standard" depart="1766.96" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2403" type="standard" depart="1767.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2404" type="standard" depart="1768.13" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2405" type="standard" depart="1768.57" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2406" type="standard" depart="1769.20" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2407" type="standard" depart="1771.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2408" type="standard" depart="1771.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2409" type="standard" depart="1772.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2410" type="standard" depart="1772.07" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2411" type="standard" depart="1773.04" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2412" type="standard" depart="1773.12" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2413" type="standard" depart="1773.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2414" type="standard" depart="1773.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2415" type="standard" depart="1775.65" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2416" type="standard" depart="1776.59" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2417" type="standard" depart="1777.37" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2418" type="standard" depart="1777.43" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2419" type="standard" depart="1778.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2420" type="standard" depart="1781.05" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2421" type="standard" depart="1781.08" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2422" type="standard" depart="1783.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2423" type="standard" depart="1783.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2424" type="standard" depart="1783.50" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2425" type="standard" depart="1783.88" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2426" type="standard" depart="1785.53" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2427" type="standard" depart="1787.22" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2428" type="standard" depart="1787.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2429" type="standard" depart="1787.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2430" type="standard" depart="1788.02" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2431" type="standard" depart="1790.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2432" type="standard" depart="1791.97" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2433" type="standard" depart="1792.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2434" type="standard" depart="1794.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2435" type="standard" depart="1794.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2436" type="standard" depart="1795.46" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2437" type="standard" depart="1796.45" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2438" type="standard" depart="1797.08" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2439" type="standard" depart="1797.72" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2440" type="standard" depart="1797.91" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2441" type="standard" depart="1797.95" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2442" type="standard" depart="1798.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2443" type="standard" depart="1798.40" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2444" type="standard" depart="1798.59" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2445" type="standard" depart="1799.22" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2446" type="standard" depart="1799.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2447" type="standard" depart="1799.67" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2448" type="standard" depart="1799.83" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2449" type="standard" depart="1799.83" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2450" type="standard" depart="1799.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2451" type="standard" depart="1800.00" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2452" type="standard" depart="1800.00" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2453" type="standard" depart="1800.06" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2454" type="standard" depart="1800.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2455" type="standard" depart="1800.75" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2456" type="standard" depart="1800.87" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2457" type="standard" depart="1800.87" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2458" type="standard" depart="1800.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2459" type="standard" depart="1801.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2460" type="standard" depart="1801.03" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2461" type="standard" depart="1801.03" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2462" type="standard" depart="1801.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2463" type="standard" depart="1801.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2464" type="standard" depart="1802.55" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2465" type="standard" depart="1802.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2466" type="standard" depart="1802.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2467" type="standard" depart="1802.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2468" type="standard" depart="1804.03" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2469" type="standard" depart="1804.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2470" type="standard" depart="1804.32" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2471" type="standard" depart="1804.42" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2472" type="standard" depart="1804.45" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2473" type="standard" depart="1804.59" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2474" type="standard" depart="1804.62" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2475" type="standard" depart="1805.75" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2476" type="standard" depart="1806.40" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2477" type="standard" depart="1806.57" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2478" type="standard" depart="1807.18" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2479" type="standard" depart="1807.72" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2480" type="standard" depart="1807.81" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2481" type="standard" depart="1807.92" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2482" type="standard" depart="1808.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2483" type="standard" depart="1808.92" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2484" type="standard" depart="1809.04" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2485" type="standard" depart="1809.51" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2486" type="standard" depart="1810.87" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2487" type="standard" depart="1812.40" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2488" type="standard" depart="1814.45" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2489" type="standard" depart="1815.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2490" type="standard" depart="1815.79" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2491" type="standard" depart="1815.99" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2492" type="standard" depart="1816.97" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2493" type="standard" depart="1817.65" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2494" type="standard" depart="1817.72" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2495" type="standard" depart="1817.83" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2496" type="standard" depart="1817.86" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2497" type="standard" depart="1817.97" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2498" type="standard" depart="1818.68" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2499" type="standard" depart="1819.39" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2500" type="standard" depart="1821.14" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2501" type="standard" depart="1821.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2502" type="standard" depart="1823.21" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2503" type="standard" depart="1823.21" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2504" type="standard" depart="1824.57" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2505" type="standard" depart="1824.65" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2506" type="standard" depart="1824.65" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2507" type="standard" depart="1827.67" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2508" type="standard" depart="1827.69" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2509" type="standard" depart="1829.09" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2510" type="standard" depart="1831.00" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2511" type="standard" depart="1834.18" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2512" type="standard" depart="1834.63" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2513" type="standard" depart="1835.12" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2514" type="standard" depart="1835.77" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2515" type="standard" depart="1835.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2516" type="standard" depart="1838.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2517" type="standard" depart="1838.78" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2518" type="standard" depart="1839.75" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2519" type="standard" depart="1842.98" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2520" type="standard" depart="1843.26" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2521" type="standard" depart="1846.29" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2522" type="standard" depart="1846.46" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2523" type="standard" depart="1847.68" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2524" type="standard" depart="1847.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2525" type="standard" depart="1848.12" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2526" type="standard" depart="1854.22" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2527" type="standard" depart="1854.84" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2528" type="standard" depart="1855.06" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2529" type="standard" depart="1855.13" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2530" type="standard" depart="1855.28" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2531" type="standard" depart="1855.37" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2532" type="standard" depart="1856.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2533" type="standard" depart="1859.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2534" type="standard" depart="1862.35" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2535" type="standard" depart="1863.08" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2536" type="standard" depart="1863.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2537" type="standard" depart="1864.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2538" type="standard" depart="1864.20" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2539" type="standard" depart="1864.30" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2540" type="standard" depart="1864.93" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2541" type="standard" depart="1865.11" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2542" type="standard" depart="1865.11" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2543" type="standard" depart="1865.81" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2544" type="standard" depart="1866.28" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2545" type="standard" depart="1866.28" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2546" type="standard" depart="1866.79" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2547" type="standard" depart="1868.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2548" type="standard" depart="1868.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2549" type="standard" depart="1870.26" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2550" type="standard" depart="1871.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2551" type="standard" depart="1871.74" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2552" type="standard" depart="1871.78" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2553" type="standard" depart="1873.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2554" type="standard" depart="1873.98" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2555" type="standard" depart="1874.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2556" type="standard" depart="1874.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2557" type="standard" depart="1874.27" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2558" type="standard" depart="1874.30" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2559" type="standard" depart="1874.51" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2560" type="standard" depart="1874.85" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2561" type="standard" depart="1879.40" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2562" type="standard" depart="1879.57" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2563" type="standard" depart="1880.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2564" type="standard" depart="1880.48" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2565" type="standard" depart="1880.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2566" type="standard" depart="1883.34" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2567" type="standard" depart="1883.68" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2568" type="standard" depart="1885.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2569" type="standard" depart="1885.18" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2570" type="standard" depart="1885.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2571" type="standard" depart="1886.23" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2572" type="standard" depart="1886.64" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2573" type="standard" depart="1886.64" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2574" type="standard" depart="1888.17" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2575" type="standard" depart="1888.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2576" type="standard" depart="1888.96" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2577" type="standard" depart="1890.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2578" type="standard" depart="1891.83" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2579" type="standard" depart="1891.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2580" type="standard" depart="1892.66" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2581" type="standard" depart="1892.82" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2582" type="standard" depart="1892.98" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2583" type="standard" depart="1893.10" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2584" type="standard" depart="1893.45" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2585" type="standard" depart="1893.64" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2586" type="standard" depart="1894.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2587" type="standard" depart="1894.23" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2588" type="standard" depart="1895.39" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2589" type="standard" depart="1896.21" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2590" type="standard" depart="1897.15" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2591" type="standard" depart="1898.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2592" type="standard" depart="1898.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2593" type="standard" depart="1898.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2594" type="standard" depart="1898.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2595" type="standard" depart="1898.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2596" type="standard" depart="1899.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2597" type="standard" depart="1901.53" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2598" type="standard" depart="1902.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2599" type="standard" depart="1902.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2600" type="standard" depart="1904.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2601" type="standard" depart="1906.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2602" type="standard" depart="1907.35" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2603" type="standard" depart="1909.59" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2604" type="standard" depart="1909.97" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2605" type="standard" depart="1909.97" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2606" type="standard" depart="1910.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2607" type="standard" depart="1910.09" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2608" type="standard" depart="1910.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2609" type="standard" depart="1910.29" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2610" type="standard" depart="1911.09" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2611" type="standard" depart="1911.40" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2612" type="standard" depart="1912.14" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2613" type="standard" depart="1913.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2614" type="standard" depart="1913.13" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2615" type="standard" depart="1913.34" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2616" type="standard" depart="1913.83" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2617" type="standard" depart="1913.91" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2618" type="standard" depart="1915.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2619" type="standard" depart="1917.64" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2620" type="standard" depart="1917.67" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2621" type="standard" depart="1919.01" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2622" type="standard" depart="1919.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2623" type="standard" depart="1919.42" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2624" type="standard" depart="1920.32" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2625" type="standard" depart="1920.68" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2626" type="standard" depart="1921.34" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2627" type="standard" depart="1922.16" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2628" type="standard" depart="1922.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2629" type="standard" depart="1922.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2630" type="standard" depart="1922.37" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2631" type="standard" depart="1922.42" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2632" type="standard" depart="1922.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2633" type="standard" depart="1922.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2634" type="standard" depart="1922.81" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2635" type="standard" depart="1923.33" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2636" type="standard" depart="1923.34" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2637" type="standard" depart="1924.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2638" type="standard" depart="1924.58" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2639" type="standard" depart="1924.59" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2640" type="standard" depart="1926.31" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2641" type="standard" depart="1926.38" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2642" type="standard" depart="1927.28" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2643" type="standard" depart="1927.34" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2644" type="standard" depart="1927.66" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2645" type="standard" depart="1929.36" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2646" type="standard" depart="1929.42" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2647" type="standard" depart="1932.16" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2648" type="standard" depart="1933.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2649" type="standard" depart="1935.79" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2650" type="standard" depart="1935.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2651" type="standard" depart="1935.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2652" type="standard" depart="1936.31" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2653" type="standard" depart="1937.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2654" type="standard" depart="1939.13" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2655" type="standard" depart="1940.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2656" type="standard" depart="1940.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2657" type="standard" depart="1940.91" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2658" type="standard" depart="1943.04" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2659" type="standard" depart="1943.26" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2660" type="standard" depart="1943.43" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2661" type="standard" depart="1943.55" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2662" type="standard" depart="1943.73" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2663" type="standard" depart="1943.85" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2664" type="standard" depart="1944.47" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2665" type="standard" depart="1945.08" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2666" type="standard" depart="1945.27" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2667" type="standard" depart="1945.62" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2668" type="standard" depart="1945.62" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2669" type="standard" depart="1946.96" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2670" type="standard" depart="1947.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2671" type="standard" depart="1947.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2672" type="standard" depart="1947.78" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2673" type="standard" depart="1947.88" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2674" type="standard" depart="1948.10" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2675" type="standard" depart="1948.28" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2676" type="standard" depart="1948.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2677" type="standard" depart="1948.36" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2678" type="standard" depart="1948.69" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2679" type="standard" depart="1949.26" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2680" type="standard" depart="1953.80" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_2681" type="standard" depart="1954.75" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2682" type="standard" depart="1954.76" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2683" type="standard" depart="1956.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2684" type="standard" depart="1957.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2685" type="standard" depart="1958.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2686" type="standard" depart="1958.37" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2687" type="standard" depart="1958.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2688" type="standard" depart="1959.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2689" type="standard" depart="1959.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2690" type="standard" depart="1959.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2691" type="standard" depart="1960.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2692" type="standard" depart="1960.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2693" type="standard" depart="1962.44" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2694" type="standard" depart="1962.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2695" type="standard" depart="1964.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2696" type="standard" depart="1965.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2697" type="standard" depart="1966.12" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2698" type="standard" depart="1970.81" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2699" type="standard" depart="1971.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2700" type="standard" depart="1971.55" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2701" type="standard" depart="1971.74" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2702" type="standard" depart="1972.15" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2703" type="standard" depart="1972.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2704" type="standard" depart="1976.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2705" type="standard" depart="1976.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2706" type="standard" depart="1976.42" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2707" type="standard" depart="1977.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2708" type="standard" depart="1977.85" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2709" type="standard" depart="1978.22" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2710" type="standard" depart="1978.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2711" type="standard" depart="1979.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2712" type="standard" depart="1979.73" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2713" type="standard" depart="1979.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2714" type="standard" depart="1980.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2715" type="standard" depart="1980.45" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2716" type="standard" depart="1982.22" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2717" type="standard" depart="1982.55" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2718" type="standard" depart="1984.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2719" type="standard" depart="1984.36" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2720" type="standard" depart="1985.89" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2721" type="standard" depart="1986.33" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2722" type="standard" depart="1991.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2723" type="standard" depart="1992.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2724" type="standard" depart="1993.06" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2725" type="standard" depart="1994.69" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2726" type="standard" depart="1995.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2727" type="standard" depart="1997.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2728" type="standard" depart="1999.33" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2729" type="standard" depart="1999.34" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2730" type="standard" depart="1999.54" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2731" type="standard" depart="2000.02" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2732" type="standard" depart="2001.40" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2733" type="standard" depart="2004.95" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2734" type="standard" depart="2005.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2735" type="standard" depart="2005.55" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2736" type="standard" depart="2006.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2737" type="standard" depart="2007.00" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2738" type="standard" depart="2008.05" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2739" type="standard" depart="2008.80" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2740" type="standard" depart="2009.29" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2741" type="standard" depart="2009.34" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2742" type="standard" depart="2009.37" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2743" type="standard" depart="2009.39" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2744" type="standard" depart="2009.67" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2745" type="standard" depart="2009.84" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2746" type="standard" depart="2011.06" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2747" type="standard" depart="2011.46" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2748" type="standard" depart="2013.52" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2749" type="standard" depart="2014.09" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2750" type="standard" depart="2014.24" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2751" type="standard" depart="2014.59" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2752" type="standard" depart="2016.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2753" type="standard" depart="2017.69" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2754" type="standard" depart="2017.71" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2755" type="standard" depart="2017.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2756" type="standard" depart="2017.76" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2757" type="standard" depart="2017.93" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2758" type="standard" depart="2017.94" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2759" type="standard" depart="2017.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2760" type="standard" depart="2018.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2761" type="standard" depart="2018.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2762" type="standard" depart="2019.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2763" type="standard" depart="2019.44" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2764" type="standard" depart="2019.52" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2765" type="standard" depart="2019.65" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2766" type="standard" depart="2020.69" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2767" type="standard" depart="2022.16" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2768" type="standard" depart="2022.17" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2769" type="standard" depart="2022.32" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2770" type="standard" depart="2023.08" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2771" type="standard" depart="2023.52" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2772" type="standard" depart="2026.97" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2773" type="standard" depart="2027.20" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2774" type="standard" depart="2027.21" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2775" type="standard" depart="2027.28" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2776" type="standard" depart="2027.32" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_2777" type="standard" depart="2027.97" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2778" type="standard" depart="2028.64" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2779" type="standard" depart="2028.84" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2780" type="standard" depart="2028.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2781" type="standard" depart="2029.69" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2782" type="standard" depart="2030.35" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2783" type="standard" depart="2030.84" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2784" type="standard" depart="2030.85" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2785" type="standard" depart="2031.11" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2786" type="standard" depart="2031.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2787" type="standard" depart="2031.62" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2788" type="standard" depart="2031.62" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2789" type="standard" depart="2031.87" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2790" type="standard" depart="2032.36" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2791" type="standard" depart="2032.86" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2792" type="standard" depart="2034.08" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2793" type="standard" depart="2034.43" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2794" type="standard" depart="2034.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2795" type="standard" depart="2034.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2796" type="standard" depart="2035.60" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2797" type="standard" depart="2036.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2798" type="standard" depart="2036.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2799" type="standard" depart="2036.72" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2800" type="standard" depart="2036.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2801" type="standard" depart="2037.49" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2802" type="standard" depart="2038.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2803" type="standard" depart="2038.53" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2804" type="standard" depart="2038.58" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2805" type="standard" depart="2038.62" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2806" type="standard" depart="2038.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2807" type="standard" depart="2041.14" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2808" type="standard" depart="2041.42" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2809" type="standard" depart="2042.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2810" type="standard" depart="2044.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2811" type="standard" depart="2047.00" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2812" type="standard" depart="2050.81" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2813" type="standard" depart="2051.32" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2814" type="standard" depart="2052.80" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2815" type="standard" depart="2052.88" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2816" type="standard" depart="2055.37" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2817" type="standard" depart="2056.09" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2818" type="standard" depart="2057.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2819" type="standard" depart="2057.69" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2820" type="standard" depart="2057.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2821" type="standard" depart="2058.53" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2822" type="standard" depart="2058.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2823" type="standard" depart="2062.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2824" type="standard" depart="2062.74" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2825" type="standard" depart="2062.84" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2826" type="standard" depart="2064.84" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2827" type="standard" depart="2065.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2828" type="standard" depart="2065.42" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2829" type="standard" depart="2065.78" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2830" type="standard" depart="2066.10" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2831" type="standard" depart="2069.00" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2832" type="standard" depart="2070.33" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2833" type="standard" depart="2071.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2834" type="standard" depart="2072.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2835" type="standard" depart="2072.63" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2836" type="standard" depart="2072.99" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2837" type="standard" depart="2073.42" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2838" type="standard" depart="2073.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2839" type="standard" depart="2073.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2840" type="standard" depart="2073.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2841" type="standard" depart="2074.36" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2842" type="standard" depart="2074.43" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2843" type="standard" depart="2075.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2844" type="standard" depart="2075.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2845" type="standard" depart="2075.42" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2846" type="standard" depart="2075.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2847" type="standard" depart="2075.64" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2848" type="standard" depart="2075.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2849" type="standard" depart="2076.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2850" type="standard" depart="2076.86" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2851" type="standard" depart="2076.94" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2852" type="standard" depart="2077.10" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2853" type="standard" depart="2077.18" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2854" type="standard" depart="2077.73" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2855" type="standard" depart="2077.73" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2856" type="standard" depart="2078.17" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2857" type="standard" depart="2079.27" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2858" type="standard" depart="2080.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2859" type="standard" depart="2081.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2860" type="standard" depart="2081.65" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2861" type="standard" depart="2082.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2862" type="standard" depart="2082.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2863" type="standard" depart="2083.73" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2864" type="standard" depart="2092.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2865" type="standard" depart="2092.45" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2866" type="standard" depart="2092.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2867" type="standard" depart="2093.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2868" type="standard" depart="2093.06" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2869" type="standard" depart="2093.15" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2870" type="standard" depart="2093.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2871" type="standard" depart="2094.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2872" type="standard" depart="2094.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2873" type="standard" depart="2094.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2874" type="standard" depart="2095.42" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2875" type="standard" depart="2095.68" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2876" type="standard" depart="2096.35" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2877" type="standard" depart="2096.45" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2878" type="standard" depart="2096.48" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2879" type="standard" depart="2096.56" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2880" type="standard" depart="2096.88" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2881" type="standard" depart="2096.91" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2882" type="standard" depart="2096.93" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2883" type="standard" depart="2097.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2884" type="standard" depart="2097.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2885" type="standard" depart="2097.63" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2886" type="standard" depart="2097.64" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2887" type="standard" depart="2097.76" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2888" type="standard" depart="2098.07" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2889" type="standard" depart="2098.07" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2890" type="standard" depart="2098.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2891" type="standard" depart="2098.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2892" type="standard" depart="2099.00" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2893" type="standard" depart="2099.00" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2894" type="standard" depart="2099.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2895" type="standard" depart="2099.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2896" type="standard" depart="2099.74" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2897" type="standard" depart="2099.74" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2898" type="standard" depart="2099.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2899" type="standard" depart="2099.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2900" type="standard" depart="2100.73" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2901" type="standard" depart="2100.92" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2902" type="standard" depart="2102.77" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2903" type="standard" depart="2102.78" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2904" type="standard" depart="2103.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2905" type="standard" depart="2106.56" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2906" type="standard" depart="2106.58" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2907" type="standard" depart="2106.67" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2908" type="standard" depart="2106.78" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2909" type="standard" depart="2107.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2910" type="standard" depart="2107.86" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2911" type="standard" depart="2112.12" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2912" type="standard" depart="2113.15" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2913" type="standard" depart="2115.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2914" type="standard" depart="2115.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2915" type="standard" depart="2115.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2916" type="standard" depart="2116.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2917" type="standard" depart="2116.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2918" type="standard" depart="2116.65" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2919" type="standard" depart="2117.80" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2920" type="standard" depart="2117.82" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2921" type="standard" depart="2119.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2922" type="standard" depart="2119.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2923" type="standard" depart="2119.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2924" type="standard" depart="2119.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2925" type="standard" depart="2120.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2926" type="standard" depart="2121.78" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2927" type="standard" depart="2123.19" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2928" type="standard" depart="2123.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2929" type="standard" depart="2123.82" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2930" type="standard" depart="2124.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2931" type="standard" depart="2124.33" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2932" type="standard" depart="2124.39" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2933" type="standard" depart="2124.43" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2934" type="standard" depart="2125.07" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2935" type="standard" depart="2125.17" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2936" type="standard" depart="2125.31" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2937" type="standard" depart="2125.97" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2938" type="standard" depart="2126.12" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2939" type="standard" depart="2126.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2940" type="standard" depart="2128.48" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2941" type="standard" depart="2129.43" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2942" type="standard" depart="2129.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2943" type="standard" depart="2129.51" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2944" type="standard" depart="2129.53" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2945" type="standard" depart="2131.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2946" type="standard" depart="2132.83" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2947" type="standard" depart="2136.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2948" type="standard" depart="2136.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2949" type="standard" depart="2136.80" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2950" type="standard" depart="2137.03" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2951" type="standard" depart="2139.34" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2952" type="standard" depart="2139.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2953" type="standard" depart="2145.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2954" type="standard" depart="2146.16" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2955" type="standard" depart="2146.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2956" type="standard" depart="2146.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2957" type="standard" depart="2147.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2958" type="standard" depart="2148.18" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2959" type="standard" depart="2150.00" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2960" type="standard" depart="2150.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2961" type="standard" depart="2150.78" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2962" type="standard" depart="2151.16" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2963" type="standard" depart="2152.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2964" type="standard" depart="2152.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2965" type="standard" depart="2154.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2966" type="standard" depart="2156.75" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2967" type="standard" depart="2156.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2968" type="standard" depart="2157.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2969" type="standard" depart="2158.55" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2970" type="standard" depart="2158.56" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2971" type="standard" depart="2158.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2972" type="standard" depart="2164.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2973" type="standard" depart="2164.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2974" type="standard" depart="2166.13" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2975" type="standard" depart="2168.05" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2976" type="standard" depart="2170.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2977" type="standard" depart="2171.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2978" type="standard" depart="2172.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2979" type="standard" depart="2172.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2980" type="standard" depart="2172.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2981" type="standard" depart="2173.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2982" type="standard" depart="2173.24" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2983" type="standard" depart="2173.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2984" type="standard" depart="2173.71" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2985" type="standard" depart="2173.92" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2986" type="standard" depart="2173.96" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2987" type="standard" depart="2174.27" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2988" type="standard" depart="2175.36" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2989" type="standard" depart="2175.76" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2990" type="standard" depart="2175.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2991" type="standard" depart="2176.09" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2992" type="standard" depart="2176.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2993" type="standard" depart="2176.72" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2994" type="standard" depart="2176.77" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2995" type="standard" depart="2177.11" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2996" type="standard" depart="2177.44" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2997" type="standard" depart="2177.81" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2998" type="standard" depart="2178.77" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2999" type="standard" depart="2179.58" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3000" type="standard" depart="2180.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3001" type="standard" depart="2181.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3002" type="standard" depart="2183.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3003" type="standard" depart="2184.50" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3004" type="standard" depart="2185.05" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3005" type="standard" depart="2185.05" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3006" type="standard" depart="2185.92" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3007" type="standard" depart="2187.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3008" type="standard" depart="2187.39" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3009" type="standard" depart="2187.39" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3010" type="standard" depart="2187.40" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3011" type="standard" depart="2189.15" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3012" type="standard" depart="2191.42" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3013" type="standard" depart="2191.42" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3014" type="standard" depart="2192.04" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3015" type="standard" depart="2192.24" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3016" type="standard" depart="2192.41" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3017" type="standard" depart="2192.59" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3018" type="standard" depart="2193.64" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3019" type="standard" depart="2194.30" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3020" type="standard" depart="2194.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3021" type="standard" depart="2196.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3022" type="standard" depart="2197.07" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3023" type="standard" depart="2197.15" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3024" type="standard" depart="2197.98" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3025" type="standard" depart="2198.79" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3026" type="standard" depart="2200.42" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3027" type="standard" depart="2203.03" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3028" type="standard" depart="2205.56" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3029" type="standard" depart="2205.80" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3030" type="standard" depart="2206.34" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3031" type="standard" depart="2207.24" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3032" type="standard" depart="2207.30" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3033" type="standard" depart="2207.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3034" type="standard" depart="2208.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3035" type="standard" depart="2209.17" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3036" type="standard" depart="2209.24" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3037" type="standard" depart="2211.57" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3038" type="standard" depart="2213.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3039" type="standard" depart="2213.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3040" type="standard" depart="2214.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3041" type="standard" depart="2214.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3042" type="standard" depart="2214.96" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3043" type="standard" depart="2215.10" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3044" type="standard" depart="2215.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3045" type="standard" depart="2216.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3046" type="standard" depart="2216.35" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_3047" type="standard" depart="2216.75" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3048" type="standard" depart="2216.84" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3049" type="standard" depart="2221.36" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3050" type="standard" depart="2222.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3051" type="standard" depart="2223.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3052" type="standard" depart="2224.35" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3053" type="standard" depart="2225.51" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3054" type="standard" depart="2226.12" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3055" type="standard" depart="2226.31" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3056" type="standard" depart="2226.40" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3057" type="standard" depart="2226.48" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3058" type="standard" depart="2226.52" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3059" type="standard" depart="2226.54" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3060" type="standard" depart="2226.62" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3061" type="standard" depart="2226.75" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3062" type="standard" depart="2228.32" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3063" type="standard" depart="2229.59" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3064" type="standard" depart="2229.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3065" type="standard" depart="2229.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3066" type="standard" depart="2230.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3067" type="standard" depart="2231.64" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3068" type="standard" depart="2235.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3069" type="standard" depart="2236.05" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3070" type="standard" depart="2237.70" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3071" type="standard" depart="2237.78" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3072" type="standard" depart="2239.62" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3073" type="standard" depart="2240.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3074" type="standard" depart="2243.75" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3075" type="standard" depart="2245.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3076" type="standard" depart="2246.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3077" type="standard" depart="2246.72" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3078" type="standard" depart="2246.75" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3079" type="standard" depart="2249.32" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3080" type="standard" depart="2249.48" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3081" type="standard" depart="2250.28" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3082" type="standard" depart="2250.78" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3083" type="standard" depart="2252.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3084" type="standard" depart="2252.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3085" type="standard" depart="2252.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3086" type="standard" depart="2252.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3087" type="standard" depart="2252.82" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3088" type="standard" depart="2253.65" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3089" type="standard" depart="2255.95" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3090" type="standard" depart="2256.23" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3091" type="standard" depart="2256.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3092" type="standard" depart="2256.66" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3093" type="standard" depart="2258.35" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3094" type="standard" depart="2258.80" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3095" type="standard" depart="2260.74" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3096" type="standard" depart="2260.95" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3097" type="standard" depart="2261.08" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3098" type="standard" depart="2261.53" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3099" type="standard" depart="2267.16" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3100" type="standard" depart="2267.41" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3101" type="standard" depart="2267.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3102" type="standard" depart="2268.16" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3103" type="standard" depart="2268.62" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3104" type="standard" depart="2271.63" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3105" type="standard" depart="2272.27" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3106" type="standard" depart="2272.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3107" type="standard" depart="2273.18" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3108" type="standard" depart="2273.25" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3109" type="standard" depart="2274.93" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3110" type="standard" depart="2275.62" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3111" type="standard" depart="2275.69" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3112" type="standard" depart="2280.27" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3113" type="standard" depart="2280.72" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3114" type="standard" depart="2281.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3115" type="standard" depart="2281.81" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_3116" type="standard" depart="2282.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3117" type="standard" depart="2282.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3118" type="standard" depart="2284.55" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3119" type="standard" depart="2285.32" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3120" type="standard" depart="2285.88" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3121" type="standard" depart="2287.84" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3122" type="standard" depart="2287.85" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3123" type="standard" depart="2289.60" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3124" type="standard" depart="2290.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3125" type="standard" depart="2291.03" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3126" type="standard" depart="2291.99" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3127" type="standard" depart="2292.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3128" type="standard" depart="2292.11" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3129" type="standard" depart="2293.02" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3130" type="standard" depart="2294.87" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3131" type="standard" depart="2295.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3132" type="standard" depart="2297.86" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3133" type="standard" depart="2298.53" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3134" type="standard" depart="2299.34" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3135" type="standard" depart="2302.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3136" type="standard" depart="2303.67" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3137" type="standard" depart="2305.58" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3138" type="standard" depart="2306.61" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3139" type="standard" depart="2307.42" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3140" type="standard" depart="2307.51" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3141" type="standard" depart="2309.64" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3142" type="standard" depart="2310.11" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3143" type="standard" depart="2310.82" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3144" type="standard" depart="2310.96" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3145" type="standard" depart="2311.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3146" type="standard" depart="2312.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3147" type="standard" depart="2312.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3148" type="standard" depart="2312.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3149" type="standard" depart="2312.67" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3150" type="standard" depart="2312.69" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3151" type="standard" depart="2314.01" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3152" type="standard" depart="2319.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3153" type="standard" depart="2320.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3154" type="standard" depart="2320.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3155" type="standard" depart="2322.13" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3156" type="standard" depart="2322.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3157" type="standard" depart="2326.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3158" type="standard" depart="2329.77" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3159" type="standard" depart="2331.60" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3160" type="standard" depart="2333.66" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3161" type="standard" depart="2334.69" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3162" type="standard" depart="2336.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3163" type="standard" depart="2336.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3164" type="standard" depart="2338.67" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3165" type="standard" depart="2338.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3166" type="standard" depart="2340.02" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3167" type="standard" depart="2340.86" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3168" type="standard" depart="2340.99" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3169" type="standard" depart="2341.17" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3170" type="standard" depart="2341.98" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3171" type="standard" depart="2342.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3172" type="standard" depart="2342.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3173" type="standard" depart="2343.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3174" type="standard" depart="2343.25" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3175" type="standard" depart="2343.59" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3176" type="standard" depart="2343.73" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3177" type="standard" depart="2343.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3178" type="standard" depart="2348.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3179" type="standard" depart="2348.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3180" type="standard" depart="2348.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3181" type="standard" depart="2351.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3182" type="standard" depart="2352.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3183" type="standard" depart="2352.72" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3184" type="standard" depart="2354.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3185" type="standard" depart="2359.14" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3186" type="standard" depart="2359.32" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3187" type="standard" depart="2359.32" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3188" type="standard" depart="2360.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3189" type="standard" depart="2361.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3190" type="standard" depart="2363.00" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3191" type="standard" depart="2363.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3192" type="standard" depart="2367.43" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3193" type="standard" depart="2368.11" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3194" type="standard" depart="2368.21" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3195" type="standard" depart="2368.25" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3196" type="standard" depart="2368.26" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3197" type="standard" depart="2368.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3198" type="standard" depart="2368.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3199" type="standard" depart="2368.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3200" type="standard" depart="2370.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3201" type="standard" depart="2374.69" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3202" type="standard" depart="2378.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3203" type="standard" depart="2378.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3204" type="standard" depart="2380.07" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3205" type="standard" depart="2380.11" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3206" type="standard" depart="2380.55" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3207" type="standard" depart="2382.72" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3208" type="standard" depart="2384.33" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3209" type="standard" depart="2384.62" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3210" type="standard" depart="2384.74" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3211" type="standard" depart="2384.79" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3212" type="standard" depart="2385.08" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3213" type="standard" depart="2385.13" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3214" type="standard" depart="2386.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3215" type="standard" depart="2387.58" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3216" type="standard" depart="2388.87" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3217" type="standard" depart="2389.78" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3218" type="standard" depart="2390.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3219" type="standard" depart="2392.11" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3220" type="standard" depart="2392.43" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3221" type="standard" depart="2392.71" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3222" type="standard" depart="2393.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3223" type="standard" depart="2393.35" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3224" type="standard" depart="2393.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3225" type="standard" depart="2394.03" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3226" type="standard" depart="2394.04" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3227" type="standard" depart="2394.29" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3228" type="standard" depart="2395.22" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3229" type="standard" depart="2395.23" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3230" type="standard" depart="2396.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3231" type="standard" depart="2396.58" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3232" type="standard" depart="2397.44" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3233" type="standard" depart="2398.24" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3234" type="standard" depart="2398.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3235" type="standard" depart="2398.34" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3236" type="standard" depart="2398.35" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3237" type="standard" depart="2398.54" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3238" type="standard" depart="2398.61" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3239" type="standard" depart="2399.51" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3240" type="standard" depart="2399.82" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3241" type="standard" depart="2399.83" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3242" type="standard" depart="2400.00" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3243" type="standard" depart="2400.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3244" type="standard" depart="2400.10" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3245" type="standard" depart="2400.13" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3246" type="standard" depart="2400.50" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3247" type="standard" depart="2400.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3248" type="standard" depart="2401.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3249" type="standard" depart="2402.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3250" type="standard" depart="2402.36" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3251" type="standard" depart="2402.36" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3252" type="standard" depart="2402.42" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3253" type="standard" depart="2402.54" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3254" type="standard" depart="2402.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3255" type="standard" depart="2403.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3256" type="standard" depart="2403.35" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3257" type="standard" depart="2403.47" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3258" type="standard" depart="2405.38" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3259" type="standard" depart="2405.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3260" type="standard" depart="2406.29" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3261" type="standard" depart="2406.33" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3262" type="standard" depart="2406.34" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3263" type="standard" depart="2407.03" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3264" type="standard" depart="2408.13" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3265" type="standard" depart="2408.83" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3266" type="standard" depart="2410.02" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3267" type="standard" depart="2410.83" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3268" type="standard" depart="2411.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3269" type="standard" depart="2412.64" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3270" type="standard" depart="2412.71" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3271" type="standard" depart="2413.51" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3272" type="standard" depart="2413.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3273" type="standard" depart="2415.74" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3274" type="standard" depart="2415.94" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3275" type="standard" depart="2415.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3276" type="standard" depart="2415.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3277" type="standard" depart="2416.42" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3278" type="standard" depart="2416.77" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3279" type="standard" depart="2417.28" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3280" type="standard" depart="2417.62" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3281" type="standard" depart="2417.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3282" type="standard" depart="2419.84" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3283" type="standard" depart="2421.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3284" type="standard" depart="2421.42" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3285" type="standard" depart="2421.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3286" type="standard" depart="2421.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3287" type="standard" depart="2423.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3288" type="standard" depart="2424.60" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3289" type="standard" depart="2425.29" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3290" type="standard" depart="2425.46" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3291" type="standard" depart="2425.63" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3292" type="standard" depart="2425.94" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3293" type="standard" depart="2427.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3294" type="standard" depart="2427.91" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3295" type="standard" depart="2429.56" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3296" type="standard" depart="2429.84" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3297" type="standard" depart="2431.25" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3298" type="standard" depart="2431.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3299" type="standard" depart="2431.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3300" type="standard" depart="2431.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3301" type="standard" depart="2431.75" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3302" type="standard" depart="2432.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3303" type="standard" depart="2432.72" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3304" type="standard" depart="2432.89" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3305" type="standard" depart="2433.39" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3306" type="standard" depart="2435.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3307" type="standard" depart="2435.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3308" type="standard" depart="2436.75" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3309" type="standard" depart="2437.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3310" type="standard" depart="2437.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3311" type="standard" depart="2439.24" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3312" type="standard" depart="2440.21" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3313" type="standard" depart="2440.24" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3314" type="standard" depart="2446.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3315" type="standard" depart="2447.08" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3316" type="standard" depart="2448.38" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3317" type="standard" depart="2448.38" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3318" type="standard" depart="2448.57" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3319" type="standard" depart="2448.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3320" type="standard" depart="2448.92" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3321" type="standard" depart="2450.84" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3322" type="standard" depart="2455.38" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3323" type="standard" depart="2456.68" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3324" type="standard" depart="2458.04" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3325" type="standard" depart="2458.90" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3326" type="standard" depart="2458.95" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3327" type="standard" depart="2458.97" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3328" type="standard" depart="2459.36" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3329" type="standard" depart="2459.40" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3330" type="standard" depart="2461.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3331" type="standard" depart="2461.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3332" type="standard" depart="2461.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3333" type="standard" depart="2462.87" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3334" type="standard" depart="2463.09" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3335" type="standard" depart="2465.37" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3336" type="standard" depart="2466.18" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3337" type="standard" depart="2469.46" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3338" type="standard" depart="2470.06" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3339" type="standard" depart="2471.04" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3340" type="standard" depart="2471.29" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3341" type="standard" depart="2472.04" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3342" type="standard" depart="2472.25" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3343" type="standard" depart="2472.26" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3344" type="standard" depart="2472.27" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3345" type="standard" depart="2473.25" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3346" type="standard" depart="2475.16" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3347" type="standard" depart="2478.32" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3348" type="standard" depart="2478.40" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3349" type="standard" depart="2479.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3350" type="standard" depart="2480.78" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3351" type="standard" depart="2482.35" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3352" type="standard" depart="2482.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3353" type="standard" depart="2483.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3354" type="standard" depart="2486.32" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3355" type="standard" depart="2489.07" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3356" type="standard" depart="2492.03" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3357" type="standard" depart="2494.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3358" type="standard" depart="2495.31" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3359" type="standard" depart="2496.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3360" type="standard" depart="2499.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3361" type="standard" depart="2500.23" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3362" type="standard" depart="2500.38" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3363" type="standard" depart="2501.22" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3364" type="standard" depart="2501.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3365" type="standard" depart="2502.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3366" type="standard" depart="2502.91" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3367" type="standard" depart="2505.22" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3368" type="standard" depart="2508.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3369" type="standard" depart="2512.47" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3370" type="standard" depart="2512.76" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3371" type="standard" depart="2512.85" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3372" type="standard" depart="2513.25" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3373" type="standard" depart="2513.59" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_3374" type="standard" depart="2515.68" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3375" type="standard" depart="2519.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3376" type="standard" depart="2519.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3377" type="standard" depart="2519.89" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3378" type="standard" depart="2520.11" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3379" type="standard" depart="2520.40" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3380" type="standard" depart="2520.77" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3381" type="standard" depart="2520.77" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3382" type="standard" depart="2521.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3383" type="standard" depart="2525.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3384" type="standard" depart="2526.69" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3385" type="standard" depart="2526.80" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3386" type="standard" depart="2526.90" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3387" type="standard" depart="2528.10" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3388" type="standard" depart="2528.41" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3389" type="standard" depart="2535.26" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3390" type="standard" depart="2535.70" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3391" type="standard" depart="2536.79" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3392" type="standard" depart="2538.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3393" type="standard" depart="2542.39" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3394" type="standard" depart="2547.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3395" type="standard" depart="2547.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3396" type="standard" depart="2550.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3397" type="standard" depart="2551.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3398" type="standard" depart="2559.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3399" type="standard" depart="2561.08" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3400" type="standard" depart="2561.68" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3401" type="standard" depart="2562.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3402" type="standard" depart="2562.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3403" type="standard" depart="2565.36" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3404" type="standard" depart="2566.81" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3405" type="standard" depart="2570.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3406" type="standard" depart="2571.95" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3407" type="standard" depart="2572.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3408" type="standard" depart="2573.23" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3409" type="standard" depart="2573.41" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3410" type="standard" depart="2574.24" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3411" type="standard" depart="2575.05" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3412" type="standard" depart="2575.83" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3413" type="standard" depart="2576.50" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3414" type="standard" depart="2578.09" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3415" type="standard" depart="2578.10" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3416" type="standard" depart="2578.11" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3417" type="standard" depart="2578.65" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3418" type="standard" depart="2579.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3419" type="standard" depart="2583.27" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3420" type="standard" depart="2587.28" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3421" type="standard" depart="2587.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3422" type="standard" depart="2587.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3423" type="standard" depart="2588.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3424" type="standard" depart="2588.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3425" type="standard" depart="2590.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3426" type="standard" depart="2594.25" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3427" type="standard" depart="2596.60" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3428" type="standard" depart="2597.51" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3429" type="standard" depart="2597.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3430" type="standard" depart="2598.28" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3431" type="standard" depart="2598.40" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3432" type="standard" depart="2598.45" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3433" type="standard" depart="2598.46" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3434" type="standard" depart="2598.97" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3435" type="standard" depart="2599.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3436" type="standard" depart="2600.68" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3437" type="standard" depart="2601.18" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3438" type="standard" depart="2602.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3439" type="standard" depart="2602.47" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3440" type="standard" depart="2603.57" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3441" type="standard" depart="2603.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3442" type="standard" depart="2604.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3443" type="standard" depart="2606.70" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3444" type="standard" depart="2607.73" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3445" type="standard" depart="2608.34" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3446" type="standard" depart="2610.27" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3447" type="standard" depart="2620.07" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3448" type="standard" depart="2621.62" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3449" type="standard" depart="2622.02" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3450" type="standard" depart="2623.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3451" type="standard" depart="2625.60" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3452" type="standard" depart="2625.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3453" type="standard" depart="2626.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3454" type="standard" depart="2626.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3455" type="standard" depart="2627.43" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3456" type="standard" depart="2627.45" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3457" type="standard" depart="2627.81" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3458" type="standard" depart="2629.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3459" type="standard" depart="2630.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3460" type="standard" depart="2631.12" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3461" type="standard" depart="2632.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3462" type="standard" depart="2632.85" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3463" type="standard" depart="2632.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3464" type="standard" depart="2633.32" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3465" type="standard" depart="2634.47" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3466" type="standard" depart="2635.99" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3467" type="standard" depart="2637.08" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3468" type="standard" depart="2637.94" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3469" type="standard" depart="2638.58" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3470" type="standard" depart="2638.58" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3471" type="standard" depart="2638.65" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3472" type="standard" depart="2638.74" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3473" type="standard" depart="2638.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3474" type="standard" depart="2638.90" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3475" type="standard" depart="2639.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3476" type="standard" depart="2642.26" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3477" type="standard" depart="2645.31" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3478" type="standard" depart="2646.04" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3479" type="standard" depart="2649.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3480" type="standard" depart="2650.39" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3481" type="standard" depart="2651.38" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3482" type="standard" depart="2651.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3483" type="standard" depart="2652.41" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3484" type="standard" depart="2653.13" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3485" type="standard" depart="2653.66" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3486" type="standard" depart="2653.83" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3487" type="standard" depart="2654.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3488" type="standard" depart="2654.21" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3489" type="standard" depart="2656.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3490" type="standard" depart="2656.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3491" type="standard" depart="2656.91" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3492" type="standard" depart="2659.06" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3493" type="standard" depart="2659.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3494" type="standard" depart="2659.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3495" type="standard" depart="2660.22" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3496" type="standard" depart="2663.99" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3497" type="standard" depart="2667.41" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3498" type="standard" depart="2668.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3499" type="standard" depart="2669.85" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_3500" type="standard" depart="2670.23" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3501" type="standard" depart="2671.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3502" type="standard" depart="2673.33" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3503" type="standard" depart="2675.98" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3504" type="standard" depart="2677.20" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3505" type="standard" depart="2677.52" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3506" type="standard" depart="2679.51" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3507" type="standard" depart="2682.17" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3508" type="standard" depart="2682.89" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3509" type="standard" depart="2683.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3510" type="standard" depart="2684.24" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3511" type="standard" depart="2684.46" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3512" type="standard" depart="2684.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3513" type="standard" depart="2685.95" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3514" type="standard" depart="2686.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3515" type="standard" depart="2687.72" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3516" type="standard" depart="2687.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3517" type="standard" depart="2688.59" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3518" type="standard" depart="2688.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3519" type="standard" depart="2688.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3520" type="standard" depart="2688.71" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3521" type="standard" depart="2688.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3522" type="standard" depart="2689.65" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3523" type="standard" depart="2689.79" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3524" type="standard" depart="2689.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3525" type="standard" depart="2690.81" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3526" type="standard" depart="2691.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3527" type="standard" depart="2692.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3528" type="standard" depart="2695.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3529" type="standard" depart="2697.94" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3530" type="standard" depart="2698.02" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3531" type="standard" depart="2698.02" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3532" type="standard" depart="2698.02" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3533" type="standard" depart="2698.37" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3534" type="standard" depart="2698.95" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3535" type="standard" depart="2699.23" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3536" type="standard" depart="2699.79" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3537" type="standard" depart="2699.79" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3538" type="standard" depart="2699.86" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3539" type="standard" depart="2699.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3540" type="standard" depart="2699.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3541" type="standard" depart="2699.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3542" type="standard" depart="2699.97" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3543" type="standard" depart="2699.98" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3544" type="standard" depart="2699.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3545" type="standard" depart="2700.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3546" type="standard" depart="2700.00" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3547" type="standard" depart="2700.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3548" type="standard" depart="2700.12" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3549" type="standard" depart="2700.27" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3550" type="standard" depart="2701.04" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3551" type="standard" depart="2701.30" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3552" type="standard" depart="2701.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3553" type="standard" depart="2701.46" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3554" type="standard" depart="2701.47" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3555" type="standard" depart="2702.35" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3556" type="standard" depart="2704.01" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3557" type="standard" depart="2704.28" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3558" type="standard" depart="2704.31" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3559" type="standard" depart="2705.71" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3560" type="standard" depart="2706.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3561" type="standard" depart="2706.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3562" type="standard" depart="2706.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3563" type="standard" depart="2708.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3564" type="standard" depart="2709.59" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3565" type="standard" depart="2710.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3566" type="standard" depart="2710.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3567" type="standard" depart="2714.26" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3568" type="standard" depart="2714.28" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3569" type="standard" depart="2715.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3570" type="standard" depart="2715.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3571" type="standard" depart="2719.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3572" type="standard" depart="2720.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3573" type="standard" depart="2720.28" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3574" type="standard" depart="2720.35" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3575" type="standard" depart="2722.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3576" type="standard" depart="2726.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3577" type="standard" depart="2726.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3578" type="standard" depart="2728.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3579" type="standard" depart="2731.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3580" type="standard" depart="2731.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3581" type="standard" depart="2731.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3582" type="standard" depart="2734.83" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3583" type="standard" depart="2734.96" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3584" type="standard" depart="2735.89" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3585" type="standard" depart="2735.89" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3586" type="standard" depart="2737.16" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3587" type="standard" depart="2737.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3588" type="standard" depart="2737.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3589" type="standard" depart="2737.52" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3590" type="standard" depart="2737.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3591" type="standard" depart="2737.86" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3592" type="standard" depart="2738.15" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3593" type="standard" depart="2739.76" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3594" type="standard" depart="2739.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3595" type="standard" depart="2740.71" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3596" type="standard" depart="2741.09" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3597" type="standard" depart="2741.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3598" type="standard" depart="2742.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3599" type="standard" depart="2743.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3600" type="standard" depart="2743.12" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3601" type="standard" depart="2743.13" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3602" type="standard" depart="2743.13" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3603" type="standard" depart="2744.73" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3604" type="standard" depart="2750.76" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3605" type="standard" depart="2752.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3606" type="standard" depart="2754.64" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3607" type="standard" depart="2754.66" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3608" type="standard" depart="2755.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3609" type="standard" depart="2757.51" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3610" type="standard" depart="2757.62" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3611" type="standard" depart="2757.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3612" type="standard" depart="2763.98" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3613" type="standard" depart="2764.12" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3614" type="standard" depart="2764.86" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3615" type="standard" depart="2765.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3616" type="standard" depart="2766.44" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3617" type="standard" depart="2768.82" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3618" type="standard" depart="2774.22" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3619" type="standard" depart="2774.39" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3620" type="standard" depart="2774.43" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3621" type="standard" depart="2774.86" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3622" type="standard" depart="2778.06" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3623" type="standard" depart="2782.12" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3624" type="standard" depart="2785.21" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3625" type="standard" depart="2785.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3626" type="standard" depart="2785.35" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3627" type="standard" depart="2785.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3628" type="standard" depart="2787.43" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3629" type="standard" depart="2788.37" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3630" type="standard" depart="2789.73" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3631" type="standard" depart="2790.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3632" type="standard" depart="2791.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3633" type="standard" depart="2792.67" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3634" type="standard" depart="2792.97" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3635" type="standard" depart="2793.92" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3636" type="standard" depart="2795.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3637" type="standard" depart="2796.27" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3638" type="standard" depart="2796.27" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3639" type="standard" depart="2799.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3640" type="standard" depart="2801.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3641" type="standard" depart="2801.91" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3642" type="standard" depart="2802.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3643" type="standard" depart="2803.78" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3644" type="standard" depart="2803.98" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3645" type="standard" depart="2805.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3646" type="standard" depart="2806.29" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3647" type="standard" depart="2806.43" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3648" type="standard" depart="2808.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3649" type="standard" depart="2808.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3650" type="standard" depart="2808.91" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3651" type="standard" depart="2809.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3652" type="standard" depart="2809.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3653" type="standard" depart="2810.73" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3654" type="standard" depart="2811.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3655" type="standard" depart="2811.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3656" type="standard" depart="2812.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3657" type="standard" depart="2814.16" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3658" type="standard" depart="2818.65" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3659" type="standard" depart="2818.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3660" type="standard" depart="2818.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3661" type="standard" depart="2818.99" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3662" type="standard" depart="2819.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3663" type="standard" depart="2819.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3664" type="standard" depart="2820.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3665" type="standard" depart="2820.70" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3666" type="standard" depart="2822.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3667" type="standard" depart="2822.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3668" type="standard" depart="2824.57" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3669" type="standard" depart="2825.24" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3670" type="standard" depart="2825.25" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3671" type="standard" depart="2825.72" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3672" type="standard" depart="2827.14" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3673" type="standard" depart="2827.35" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3674" type="standard" depart="2828.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3675" type="standard" depart="2828.50" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3676" type="standard" depart="2828.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3677" type="standard" depart="2832.10" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3678" type="standard" depart="2832.58" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3679" type="standard" depart="2832.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3680" type="standard" depart="2832.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3681" type="standard" depart="2833.16" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3682" type="standard" depart="2833.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3683" type="standard" depart="2837.12" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3684" type="standard" depart="2838.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3685" type="standard" depart="2839.64" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3686" type="standard" depart="2839.86" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3687" type="standard" depart="2839.89" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3688" type="standard" depart="2845.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3689" type="standard" depart="2847.19" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3690" type="standard" depart="2848.21" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3691" type="standard" depart="2848.24" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3692" type="standard" depart="2848.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3693" type="standard" depart="2848.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3694" type="standard" depart="2850.04" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3695" type="standard" depart="2850.86" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3696" type="standard" depart="2854.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3697" type="standard" depart="2854.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3698" type="standard" depart="2854.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3699" type="standard" depart="2856.87" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3700" type="standard" depart="2857.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3701" type="standard" depart="2857.80" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3702" type="standard" depart="2858.14" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3703" type="standard" depart="2858.18" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3704" type="standard" depart="2861.37" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3705" type="standard" depart="2865.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3706" type="standard" depart="2866.55" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3707" type="standard" depart="2866.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3708" type="standard" depart="2868.44" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3709" type="standard" depart="2868.63" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3710" type="standard" depart="2869.18" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3711" type="standard" depart="2869.22" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3712" type="standard" depart="2870.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3713" type="standard" depart="2870.68" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3714" type="standard" depart="2871.21" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3715" type="standard" depart="2871.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3716" type="standard" depart="2871.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3717" type="standard" depart="2873.45" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3718" type="standard" depart="2873.50" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3719" type="standard" depart="2873.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3720" type="standard" depart="2873.91" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3721" type="standard" depart="2874.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3722" type="standard" depart="2874.69" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3723" type="standard" depart="2874.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3724" type="standard" depart="2877.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3725" type="standard" depart="2877.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3726" type="standard" depart="2878.12" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3727" type="standard" depart="2879.25" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3728" type="standard" depart="2879.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3729" type="standard" depart="2880.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3730" type="standard" depart="2882.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3731" type="standard" depart="2883.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3732" type="standard" depart="2884.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3733" type="standard" depart="2884.26" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3734" type="standard" depart="2885.04" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3735" type="standard" depart="2885.05" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3736" type="standard" depart="2886.28" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3737" type="standard" depart="2886.44" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3738" type="standard" depart="2887.69" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3739" type="standard" depart="2887.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3740" type="standard" depart="2887.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3741" type="standard" depart="2887.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3742" type="standard" depart="2887.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3743" type="standard" depart="2887.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3744" type="standard" depart="2889.70" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3745" type="standard" depart="2889.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3746" type="standard" depart="2890.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3747" type="standard" depart="2891.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3748" type="standard" depart="2891.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3749" type="standard" depart="2892.13" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3750" type="standard" depart="2892.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3751" type="standard" depart="2893.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3752" type="standard" depart="2894.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3753" type="standard" depart="2894.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3754" type="standard" depart="2901.79" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3755" type="standard" depart="2903.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3756" type="standard" depart="2904.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3757" type="standard" depart="2904.74" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3758" type="standard" depart="2906.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3759" type="standard" depart="2907.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3760" type="standard" depart="2907.31" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3761" type="standard" depart="2907.37" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3762" type="standard" depart="2907.37" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3763" type="standard" depart="2907.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3764" type="standard" depart="2908.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3765" type="standard" depart="2910.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3766" type="standard" depart="2910.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3767" type="standard" depart="2910.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3768" type="standard" depart="2911.04" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3769" type="standard" depart="2913.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3770" type="standard" depart="2915.77" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3771" type="standard" depart="2915.95" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3772" type="standard" depart="2915.98" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3773" type="standard" depart="2916.45" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3774" type="standard" depart="2916.46" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3775" type="standard" depart="2916.50" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3776" type="standard" depart="2916.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3777" type="standard" depart="2917.95" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3778" type="standard" depart="2918.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3779" type="standard" depart="2919.84" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3780" type="standard" depart="2921.09" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3781" type="standard" depart="2922.20" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3782" type="standard" depart="2922.50" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3783" type="standard" depart="2924.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3784" type="standard" depart="2925.00" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3785" type="standard" depart="2925.41" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3786" type="standard" depart="2925.47" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3787" type="standard" depart="2927.13" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3788" type="standard" depart="2927.19" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3789" type="standard" depart="2927.71" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3790" type="standard" depart="2927.97" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3791" type="standard" depart="2929.27" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3792" type="standard" depart="2929.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3793" type="standard" depart="2931.66" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3794" type="standard" depart="2932.89" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3795" type="standard" depart="2933.89" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3796" type="standard" depart="2934.32" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3797" type="standard" depart="2934.56" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3798" type="standard" depart="2934.78" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3799" type="standard" depart="2935.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3800" type="standard" depart="2936.61" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3801" type="standard" depart="2938.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3802" type="standard" depart="2939.82" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3803" type="standard" depart="2941.39" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3804" type="standard" depart="2942.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3805" type="standard" depart="2942.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3806" type="standard" depart="2942.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3807" type="standard" depart="2942.89" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3808" type="standard" depart="2942.90" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3809" type="standard" depart="2942.90" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3810" type="standard" depart="2943.29" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3811" type="standard" depart="2943.78" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3812" type="standard" depart="2944.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3813" type="standard" depart="2944.77" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3814" type="standard" depart="2944.77" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3815" type="standard" depart="2945.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3816" type="standard" depart="2945.45" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3817" type="standard" depart="2948.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3818" type="standard" depart="2949.30" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3819" type="standard" depart="2950.59" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3820" type="standard" depart="2951.75" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3821" type="standard" depart="2953.89" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3822" type="standard" depart="2954.07" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3823" type="standard" depart="2956.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3824" type="standard" depart="2956.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3825" type="standard" depart="2957.40" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3826" type="standard" depart="2958.56" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3827" type="standard" depart="2958.69" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3828" type="standard" depart="2960.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3829" type="standard" depart="2961.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3830" type="standard" depart="2961.78" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3831" type="standard" depart="2961.95" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3832" type="standard" depart="2962.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3833" type="standard" depart="2962.96" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3834" type="standard" depart="2964.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3835" type="standard" depart="2964.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3836" type="standard" depart="2964.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3837" type="standard" depart="2964.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3838" type="standard" depart="2965.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3839" type="standard" depart="2968.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3840" type="standard" depart="2968.25" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3841" type="standard" depart="2969.67" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3842" type="standard" depart="2969.91" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3843" type="standard" depart="2973.61" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3844" type="standard" depart="2974.36" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3845" type="standard" depart="2974.47" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3846" type="standard" depart="2974.94" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3847" type="standard" depart="2977.17" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3848" type="standard" depart="2977.83" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3849" type="standard" depart="2979.43" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3850" type="standard" depart="2980.02" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3851" type="standard" depart="2982.24" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3852" type="standard" depart="2984.94" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3853" type="standard" depart="2984.95" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3854" type="standard" depart="2985.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3855" type="standard" depart="2989.29" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3856" type="standard" depart="2989.30" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3857" type="standard" depart="2989.43" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3858" type="standard" depart="2996.25" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3859" type="standard" depart="2996.36" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3860" type="standard" depart="2997.32" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3861" type="standard" depart="2997.56" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3862" type="standard" depart="2997.75" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3863" type="standard" depart="2999.48" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3864" type="standard" depart="2999.78" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3865" type="standard" depart="3000.17" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3866" type="standard" depart="3000.25" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3867" type="standard" depart="3001.65" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3868" type="standard" depart="3001.69" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3869" type="standard" depart="3001.92" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3870" type="standard" depart="3002.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3871" type="standard" depart="3002.91" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3872" type="standard" depart="3004.32" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3873" type="standard" depart="3004.42" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3874" type="standard" depart="3006.69" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3875" type="standard" depart="3014.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3876" type="standard" depart="3015.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3877" type="standard" depart="3016.48" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3878" type="standard" depart="3016.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3879" type="standard" depart="3017.70" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3880" type="standard" depart="3022.77" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3881" type="standard" depart="3023.31" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3882" type="standard" depart="3023.31" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3883" type="standard" depart="3023.73" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3884" type="standard" depart="3027.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3885" type="standard" depart="3027.62" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3886" type="standard" depart="3032.25" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3887" type="standard" depart="3032.67" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3888" type="standard" depart="3032.72" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3889" type="standard" depart="3032.85" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3890" type="standard" depart="3033.54" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3891" type="standard" depart="3034.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3892" type="standard" depart="3039.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3893" type="standard" depart="3039.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3894" type="standard" depart="3043.51" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3895" type="standard" depart="3043.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3896" type="standard" depart="3043.69" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3897" type="standard" depart="3050.96" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3898" type="standard" depart="3057.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3899" type="standard" depart="3058.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3900" type="standard" depart="3058.39" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3901" type="standard" depart="3060.81" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3902" type="standard" depart="3061.49" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3903" type="standard" depart="3066.69" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3904" type="standard" depart="3068.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3905" type="standard" depart="3070.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3906" type="standard" depart="3071.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3907" type="standard" depart="3071.23" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3908" type="standard" depart="3071.69" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3909" type="standard" depart="3073.05" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3910" type="standard" depart="3073.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3911" type="standard" depart="3074.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3912" type="standard" depart="3075.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3913" type="standard" depart="3075.96" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3914" type="standard" depart="3076.53" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3915" type="standard" depart="3077.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3916" type="standard" depart="3077.68" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3917" type="standard" depart="3082.81" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3918" type="standard" depart="3084.00" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3919" type="standard" depart="3085.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3920" type="standard" depart="3086.34" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3921" type="standard" depart="3087.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3922" type="standard" depart="3094.60" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3923" type="standard" depart="3095.13" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3924" type="standard" depart="3095.38" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3925" type="standard" depart="3100.07" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3926" type="standard" depart="3101.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3927" type="standard" depart="3101.99" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3928" type="standard" depart="3103.23" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3929" type="standard" depart="3103.67" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3930" type="standard" depart="3103.78" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3931" type="standard" depart="3103.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3932" type="standard" depart="3105.19" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3933" type="standard" depart="3107.42" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3934" type="standard" depart="3107.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3935" type="standard" depart="3110.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3936" type="standard" depart="3110.87" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3937" type="standard" depart="3111.45" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3938" type="standard" depart="3111.64" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3939" type="standard" depart="3112.18" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3940" type="standard" depart="3112.65" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3941" type="standard" depart="3112.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3942" type="standard" depart="3112.81" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3943" type="standard" depart="3113.55" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3944" type="standard" depart="3115.30" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3945" type="standard" depart="3115.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3946" type="standard" depart="3116.33" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3947" type="standard" depart="3116.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3948" type="standard" depart="3116.42" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3949" type="standard" depart="3116.54" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3950" type="standard" depart="3118.03" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3951" type="standard" depart="3119.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3952" type="standard" depart="3119.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3953" type="standard" depart="3121.48" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3954" type="standard" depart="3121.67" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3955" type="standard" depart="3122.66" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3956" type="standard" depart="3123.62" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3957" type="standard" depart="3124.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3958" type="standard" depart="3125.78" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3959" type="standard" depart="3125.78" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3960" type="standard" depart="3126.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3961" type="standard" depart="3127.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3962" type="standard" depart="3128.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3963" type="standard" depart="3130.46" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3964" type="standard" depart="3131.43" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3965" type="standard" depart="3131.55" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3966" type="standard" depart="3132.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3967" type="standard" depart="3132.87" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3968" type="standard" depart="3132.98" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3969" type="standard" depart="3134.37" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3970" type="standard" depart="3134.85" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3971" type="standard" depart="3135.00" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3972" type="standard" depart="3136.43" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3973" type="standard" depart="3138.81" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3974" type="standard" depart="3138.81" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3975" type="standard" depart="3140.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3976" type="standard" depart="3140.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3977" type="standard" depart="3141.29" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3978" type="standard" depart="3141.30" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3979" type="standard" depart="3141.37" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3980" type="standard" depart="3141.37" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3981" type="standard" depart="3143.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3982" type="standard" depart="3145.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3983" type="standard" depart="3147.27" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3984" type="standard" depart="3147.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3985" type="standard" depart="3147.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3986" type="standard" depart="3148.31" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3987" type="standard" depart="3149.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3988" type="standard" depart="3149.53" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3989" type="standard" depart="3149.60" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3990" type="standard" depart="3150.09" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3991" type="standard" depart="3150.65" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3992" type="standard" depart="3150.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3993" type="standard" depart="3150.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3994" type="standard" depart="3151.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3995" type="standard" depart="3153.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3996" type="standard" depart="3153.63" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3997" type="standard" depart="3154.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3998" type="standard" depart="3154.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3999" type="standard" depart="3154.83" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4000" type="standard" depart="3157.40" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4001" type="standard" depart="3157.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4002" type="standard" depart="3158.03" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4003" type="standard" depart="3158.10" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4004" type="standard" depart="3159.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4005" type="standard" depart="3161.82" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4006" type="standard" depart="3163.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4007" type="standard" depart="3164.17" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4008" type="standard" depart="3165.39" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_4009" type="standard" depart="3165.54" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4010" type="standard" depart="3167.54" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4011" type="standard" depart="3167.63" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_4012" type="standard" depart="3167.88" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4013" type="standard" depart="3168.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4014" type="standard" depart="3169.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4015" type="standard" depart="3170.75" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4016" type="standard" depart="3172.16" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4017" type="standard" depart="3172.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4018" type="standard" depart="3173.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4019" type="standard" depart="3174.12" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4020" type="standard" depart="3174.99" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4021" type="standard" depart="3175.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4022" type="standard" depart="3175.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4023" type="standard" depart="3175.34" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4024" type="standard" depart="3177.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4025" type="standard" depart="3179.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4026" type="standard" depart="3179.71" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4027" type="standard" depart="3180.71" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4028" type="standard" depart="3182.82" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4029" type="standard" depart="3183.17" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4030" type="standard" depart="3183.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4031" type="standard" depart="3183.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4032" type="standard" depart="3186.82" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4033" type="standard" depart="3188.69" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4034" type="standard" depart="3188.69" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4035" type="standard" depart="3189.48" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4036" type="standard" depart="3198.50" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4037" type="standard" depart="3199.54" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4038" type="standard" depart="3205.41" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4039" type="standard" depart="3205.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4040" type="standard" depart="3206.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4041" type="standard" depart="3207.19" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4042" type="standard" depart="3208.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4043" type="standard" depart="3215.77" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_4044" type="standard" depart="3218.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4045" type="standard" depart="3220.12" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4046" type="standard" depart="3230.16" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_4047" type="standard" depart="3232.80" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_4048" type="standard" depart="3232.89" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4049" type="standard" depart="3232.90" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4050" type="standard" depart="3233.91" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4051" type="standard" depart="3233.92" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_4052" type="standard" depart="3234.62" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4053" type="standard" depart="3235.50" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4054" type="standard" depart="3236.26" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4055" type="standard" depart="3237.44" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4056" type="standard" depart="3238.21" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4057" type="standard" depart="3239.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4058" type="standard" depart="3239.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4059" type="standard" depart="3243.69" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4060" type="standard" depart="3244.26" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4061" type="standard" depart="3247.64" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4062" type="standard" depart="3249.30" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4063" type="standard" depart="3249.35" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4064" type="standard" depart="3249.40" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4065" type="standard" depart="3250.91" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4066" type="standard" depart="3251.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4067" type="standard" depart="3251.55" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4068" type="standard" depart="3252.02" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4069" type="standard" depart="3253.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4070" type="standard" depart="3253.26" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4071" type="standard" depart="3253.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4072" type="standard" depart="3257.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4073" type="standard" depart="3257.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4074" type="standard" depart="3259.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4075" type="standard" depart="3259.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4076" type="standard" depart="3261.58" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4077" type="standard" depart="3263.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4078" type="standard" depart="3263.20" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4079" type="standard" depart="3265.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4080" type="standard" depart="3266.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4081" type="standard" depart="3266.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4082" type="standard" depart="3266.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4083" type="standard" depart="3266.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4084" type="standard" depart="3267.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4085" type="standard" depart="3268.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4086" type="standard" depart="3268.81" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4087" type="standard" depart="3271.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4088" type="standard" depart="3272.15" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_4089" type="standard" depart="3272.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4090" type="standard" depart="3273.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4091" type="standard" depart="3276.34" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4092" type="standard" depart="3276.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4093" type="standard" depart="3280.00" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4094" type="standard" depart="3280.71" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4095" type="standard" depart="3282.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4096" type="standard" depart="3283.08" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4097" type="standard" depart="3284.24" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4098" type="standard" depart="3284.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4099" type="standard" depart="3285.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4100" type="standard" depart="3285.74" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4101" type="standard" depart="3287.32" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4102" type="standard" depart="3288.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4103" type="standard" depart="3288.92" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4104" type="standard" depart="3288.92" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4105" type="standard" depart="3289.17" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4106" type="standard" depart="3289.40" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4107" type="standard" depart="3289.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4108" type="standard" depart="3289.93" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4109" type="standard" depart="3290.68" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4110" type="standard" depart="3291.83" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4111" type="standard" depart="3292.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_4112" type="standard" depart="3292.27" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4113" type="standard" depart="3292.27" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4114" type="standard" depart="3292.75" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4115" type="standard" depart="3292.96" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4116" type="standard" depart="3292.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4117" type="standard" depart="3294.34" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4118" type="standard" depart="3294.77" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4119" type="standard" depart="3295.38" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4120" type="standard" depart="3295.48" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4121" type="standard" depart="3297.97" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4122" type="standard" depart="3299.80" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_4123" type="standard" depart="3299.93" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4124" type="standard" depart="3299.97" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_4125" type="standard" depart="3299.99" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4126" type="standard" depart="3300.00" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4127" type="standard" depart="3300.00" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4128" type="standard" depart="3300.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4129" type="standard" depart="3300.23" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4130" type="standard" depart="3301.09" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4131" type="standard" depart="3301.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4132" type="standard" depart="3303.22" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4133" type="standard" depart="3303.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4134" type="standard" depart="3305.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_4135" type="standard" depart="3308.31" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4136" type="standard" depart="3311.82" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4137" type="standard" depart="3313.27" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4138" type="standard" depart="3315.63" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4139" type="standard" depart="3316.04" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4140" type="standard" depart="3316.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4141" type="standard" depart="3316.32" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4142" type="standard" depart="3318.76" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4143" type="standard" depart="3319.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4144" type="standard" depart="3325.85" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4145" type="standard" depart="3326.13" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4146" type="standard" depart="3327.31" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4147" type="standard" depart="3327.86" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4148" type="standard" depart="3328.35" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4149" type="standard" depart="3328.36" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4150" type="standard" depart="3329.39" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_4151" type="standard" depart="3330.95" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4152" type="standard" depart="3331.59" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4153" type="standard" depart="3331.86" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4154" type="standard" depart="3332.61" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4155" type="standard" depart="3333.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4156" type="standard" depart="3335.40" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4157" type="standard" depart="3335.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4158" type="standard" depart="3337.97" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4159" type="standard" depart="3339.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4160" type="standard" depart="3339.87" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4161" type="standard" depart="3340.00" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4162" type="standard" depart="3342.00" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4163" type="standard" depart="3347.60" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4164" type="standard" depart="3347.70" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4165" type="standard" depart="3355.15" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_4166" type="standard" depart="3355.48" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4167" type="standard" depart="3355.82" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4168" type="standard" depart="3360.97" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4169" type="standard" depart="3361.50" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4170" type="standard" depart="3362.31" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4171" type="standard" depart="3362.32" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4172" type="standard" depart="3363.57" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4173" type="standard" depart="3364.41" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4174" type="standard" depart="3366.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4175" type="standard" depart="3366.90" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4176" type="standard" depart="3371.74" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4177" type="standard" depart="3371.90" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4178" type="standard" depart="3372.07" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4179" type="standard" depart="3372.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4180" type="standard" depart="3374.70" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4181" type="standard" depart="3376.54" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4182" type="standard" depart="3376.71" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4183" type="standard" depart="3378.97" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4184" type="standard" depart="3379.33" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4185" type="standard" depart="3382.87" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4186" type="standard" depart="3383.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4187" type="standard" depart="3386.97" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4188" type="standard" depart="3389.68" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_4189" type="standard" depart="3390.43" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_4190" type="standard" depart="3394.19" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4191" type="standard" depart="3394.41" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4192" type="standard" depart="3394.78" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4193" type="standard" depart="3395.03" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4194" type="standard" depart="3397.89" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4195" type="standard" depart="3403.31" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4196" type="standard" depart="3404.82" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4197" type="standard" depart="3406.39" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4198" type="standard" depart="3406.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4199" type="standard" depart="3408.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4200" type="standard" depart="3410.39" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4201" type="standard" depart="3411.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4202" type="standard" depart="3412.21" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4203" type="standard" depart="3412.42" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4204" type="standard" depart="3414.47" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4205" type="standard" depart="3414.47" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4206" type="standard" depart="3414.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4207" type="standard" depart="3414.95" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4208" type="standard" depart="3417.64" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4209" type="standard" depart="3417.64" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4210" type="standard" depart="3418.83" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4211" type="standard" depart="3418.83" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4212" type="standard" depart="3424.22" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4213" type="standard" depart="3424.38" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4214" type="standard" depart="3424.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4215" type="standard" depart="3425.52" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4216" type="standard" depart="3426.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4217" type="standard" depart="3427.16" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4218" type="standard" depart="3432.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4219" type="standard" depart="3434.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4220" type="standard" depart="3435.07" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4221" type="standard" depart="3435.95" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4222" type="standard" depart="3439.85" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4223" type="standard" depart="3443.58" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4224" type="standard" depart="3445.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4225" type="standard" depart="3446.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_4226" type="standard" depart="3447.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4227" type="standard" depart="3448.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4228" type="standard" depart="3448.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4229" type="standard" depart="3451.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4230" type="standard" depart="3453.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4231" type="standard" depart="3454.05" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4232" type="standard" depart="3457.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4233" type="standard" depart="3459.09" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4234" type="standard" depart="3460.68" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4235" type="standard" depart="3463.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4236" type="standard" depart="3464.74" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4237" type="standard" depart="3464.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4238" type="standard" depart="3465.49" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4239" type="standard" depart="3467.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4240" type="standard" depart="3469.40" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4241" type="standard" depart="3469.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4242" type="standard" depart="3470.66" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4243" type="standard" depart="3471.11" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4244" type="standard" depart="3472.58" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4245" type="standard" depart="3473.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4246" type="standard" depart="3473.30" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_4247" type="standard" depart="3474.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4248" type="standard" depart="3475.69" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4249" type="standard" depart="3476.41" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4250" type="standard" depart="3476.45" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4251" type="standard" depart="3476.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4252" type="standard" depart="3477.17" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4253" type="standard" depart="3477.26" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4254" type="standard" depart="3477.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4255" type="standard" depart="3477.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4256" type="standard" depart="3479.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4257" type="standard" depart="3479.08" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4258" type="standard" depart="3479.85" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4259" type="standard" depart="3479.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4260" type="standard" depart="3482.09" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4261" type="standard" depart="3482.70" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4262" type="standard" depart="3482.71" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4263" type="standard" depart="3482.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4264" type="standard" depart="3483.36" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4265" type="standard" depart="3485.49" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_4266" type="standard" depart="3485.68" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4267" type="standard" depart="3489.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_4268" type="standard" depart="3489.33" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4269" type="standard" depart="3490.10" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4270" type="standard" depart="3492.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4271" type="standard" depart="3492.83" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4272" type="standard" depart="3495.57" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_4273" type="standard" depart="3497.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4274" type="standard" depart="3498.49" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4275" type="standard" depart="3499.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4276" type="standard" depart="3501.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4277" type="standard" depart="3502.89" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4278" type="standard" depart="3508.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4279" type="standard" depart="3509.71" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4280" type="standard" depart="3511.26" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4281" type="standard" depart="3511.27" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4282" type="standard" depart="3513.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4283" type="standard" depart="3515.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4284" type="standard" depart="3517.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4285" type="standard" depart="3517.84" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4286" type="standard" depart="3518.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4287" type="standard" depart="3520.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4288" type="standard" depart="3521.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4289" type="standard" depart="3521.41" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4290" type="standard" depart="3524.86" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4291" type="standard" depart="3525.14" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4292" type="standard" depart="3526.11" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4293" type="standard" depart="3526.12" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4294" type="standard" depart="3527.33" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4295" type="standard" depart="3528.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4296" type="standard" depart="3529.78" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4297" type="standard" depart="3530.73" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4298" type="standard" depart="3530.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4299" type="standard" depart="3531.97" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4300" type="standard" depart="3531.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4301" type="standard" depart="3531.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4302" type="standard" depart="3532.25" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4303" type="standard" depart="3532.26" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4304" type="standard" depart="3533.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4305" type="standard" depart="3539.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4306" type="standard" depart="3542.93" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4307" type="standard" depart="3543.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4308" type="standard" depart="3543.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4309" type="standard" depart="3544.38" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4310" type="standard" depart="3544.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4311" type="standard" depart="3545.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4312" type="standard" depart="3545.76" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4313" type="standard" depart="3545.89" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4314" type="standard" depart="3547.46" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4315" type="standard" depart="3547.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4316" type="standard" depart="3548.13" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4317" type="standard" depart="3551.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4318" type="standard" depart="3551.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4319" type="standard" depart="3551.49" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4320" type="standard" depart="3552.03" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4321" type="standard" depart="3554.52" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4322" type="standard" depart="3554.93" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4323" type="standard" depart="3555.15" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4324" type="standard" depart="3557.18" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4325" type="standard" depart="3557.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4326" type="standard" depart="3559.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4327" type="standard" depart="3567.14" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4328" type="standard" depart="3570.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4329" type="standard" depart="3572.94" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4330" type="standard" depart="3575.88" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4331" type="standard" depart="3577.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4332" type="standard" depart="3579.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4333" type="standard" depart="3579.91" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4334" type="standard" depart="3580.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4335" type="standard" depart="3581.61" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4336" type="standard" depart="3581.77" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4337" type="standard" depart="3582.07" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4338" type="standard" depart="3583.70" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4339" type="standard" depart="3583.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4340" type="standard" depart="3587.00" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4341" type="standard" depart="3587.32" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4342" type="standard" depart="3587.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4343" type="standard" depart="3588.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4344" type="standard" depart="3588.30" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4345" type="standard" depart="3588.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4346" type="standard" depart="3588.62" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4347" type="standard" depart="3590.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4348" type="standard" depart="3590.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4349" type="standard" depart="3590.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4350" type="standard" depart="3590.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4351" type="standard" depart="3590.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4352" type="standard" depart="3593.34" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4353" type="standard" depart="3593.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4354" type="standard" depart="3596.91" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4355" type="standard" depart="3597.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4356" type="standard" depart="3597.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4357" type="standard" depart="3597.63" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4358" type="standard" depart="3597.98" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4359" type="standard" depart="3599.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_4360" type="standard" depart="3599.47" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4361" type="standard" depart="3599.53" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4362" type="standard" depart="3599.81" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4363" type="standard" depart="3599.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4364" type="standard" depart="3599.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
</routes>
