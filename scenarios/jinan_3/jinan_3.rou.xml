<routes>
  <vType id="standard" length="5" minGap="2.5" accel="2.0" decel="4.5" maxSpeed="11.111" tau="2" sigma="0" speedDev="0"/>
  <vehicle id="flow_0" type="standard" depart="0.01" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1" type="standard" depart="0.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2" type="standard" depart="0.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3" type="standard" depart="0.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4" type="standard" depart="0.16" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5" type="standard" depart="1.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_6" type="standard" depart="2.46" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_7" type="standard" depart="2.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_8" type="standard" depart="3.79" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_9" type="standard" depart="4.09" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_10" type="standard" depart="4.90" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_11" type="standard" depart="4.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_12" type="standard" depart="5.04" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_13" type="standard" depart="5.57" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_14" type="standard" depart="5.69" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_15" type="standard" depart="5.87" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_16" type="standard" depart="5.87" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_17" type="standard" depart="5.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_18" type="standard" depart="5.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_19" type="standard" depart="6.00" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_20" type="standard" depart="6.01" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_21" type="standard" depart="6.41" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_22" type="standard" depart="7.92" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_23" type="standard" depart="7.98" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_24" type="standard" depart="8.29" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_25" type="standard" depart="8.31" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_26" type="standard" depart="8.42" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_27" type="standard" depart="8.49" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_28" type="standard" depart="8.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_29" type="standard" depart="8.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_30" type="standard" depart="9.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_31" type="standard" depart="10.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_32" type="standard" depart="10.37" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_33" type="standard" depart="10.42" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_34" type="standard" depart="10.90" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_35" type="standard" depart="10.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_36" type="standard" depart="10.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_37" type="standard" depart="11.43" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_38" type="standard" depart="13.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_39" type="standard" depart="14.92" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_40" type="standard" depart="15.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_41" type="standard" depart="15.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_42" type="standard" depart="16.04" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_43" type="standard" depart="16.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_44" type="standard" depart="17.78" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_45" type="standard" depart="18.22" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_46" type="standard" depart="19.31" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_47" type="standard" depart="19.39" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_48" type="standard" depart="19.51" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_49" type="standard" depart="19.85" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_50" type="standard" depart="20.33" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_51" type="standard" depart="20.87" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_52" type="standard" depart="22.11" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_53" type="standard" depart="22.59" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_54" type="standard" depart="22.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_55" type="standard" depart="23.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_56" type="standard" depart="23.96" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_57" type="standard" depart="24.44" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_58" type="standard" depart="25.35" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_59" type="standard" depart="27.36" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_60" type="standard" depart="27.42" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_61" type="standard" depart="27.58" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_62" type="standard" depart="28.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_63" type="standard" depart="28.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_64" type="standard" depart="30.06" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_65" type="standard" depart="30.31" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_66" type="standard" depart="31.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_67" type="standard" depart="31.59" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_68" type="standard" depart="31.65" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_69" type="standard" depart="32.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_70" type="standard" depart="33.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_71" type="standard" depart="34.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_72" type="standard" depart="36.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_73" type="standard" depart="36.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_74" type="standard" depart="37.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_75" type="standard" depart="38.11" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_76" type="standard" depart="38.19" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_77" type="standard" depart="38.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_78" type="standard" depart="38.91" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_79" type="standard" depart="38.92" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_80" type="standard" depart="39.02" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_81" type="standard" depart="39.02" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_82" type="standard" depart="40.08" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_83" type="standard" depart="40.34" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_84" type="standard" depart="41.15" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_85" type="standard" depart="41.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_86" type="standard" depart="41.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_87" type="standard" depart="41.47" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_88" type="standard" depart="41.95" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_89" type="standard" depart="42.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_90" type="standard" depart="42.35" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_91" type="standard" depart="42.63" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_92" type="standard" depart="44.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_93" type="standard" depart="44.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_94" type="standard" depart="44.36" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_95" type="standard" depart="44.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_96" type="standard" depart="44.77" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_97" type="standard" depart="44.86" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_98" type="standard" depart="45.26" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_99" type="standard" depart="45.27" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_100" type="standard" depart="46.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_101" type="standard" depart="46.49" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_102" type="standard" depart="46.51" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_103" type="standard" depart="46.76" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_104" type="standard" depart="48.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_105" type="standard" depart="49.04" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_106" type="standard" depart="49.41" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_107" type="standard" depart="49.44" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_108" type="standard" depart="49.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_109" type="standard" depart="50.47" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_110" type="standard" depart="50.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_111" type="standard" depart="50.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_112" type="standard" depart="51.17" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_113" type="standard" depart="51.41" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_114" type="standard" depart="52.10" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_115" type="standard" depart="52.70" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_116" type="standard" depart="52.80" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_117" type="standard" depart="53.04" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_118" type="standard" depart="53.17" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_119" type="standard" depart="53.24" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_120" type="standard" depart="53.77" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_121" type="standard" depart="53.90" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_122" type="standard" depart="54.25" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_123" type="standard" depart="54.82" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_124" type="standard" depart="55.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_125" type="standard" depart="55.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_126" type="standard" depart="55.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_127" type="standard" depart="55.59" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_128" type="standard" depart="56.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_129" type="standard" depart="56.76" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_130" type="standard" depart="56.93" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_131" type="standard" depart="57.77" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_132" type="standard" depart="57.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_133" type="standard" depart="57.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_134" type="standard" depart="58.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_135" type="standard" depart="58.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_136" type="standard" depart="58.81" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_137" type="standard" depart="59.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_138" type="standard" depart="59.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_139" type="standard" depart="62.04" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_140" type="standard" depart="64.30" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_141" type="standard" depart="64.34" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_142" type="standard" depart="65.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_143" type="standard" depart="65.24" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_144" type="standard" depart="65.31" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_145" type="standard" depart="66.24" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_146" type="standard" depart="66.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_147" type="standard" depart="67.30" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_148" type="standard" depart="68.53" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_149" type="standard" depart="69.02" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_150" type="standard" depart="70.44" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_151" type="standard" depart="72.30" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_152" type="standard" depart="72.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_153" type="standard" depart="72.82" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_154" type="standard" depart="72.96" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_155" type="standard" depart="73.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_156" type="standard" depart="73.91" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_157" type="standard" depart="74.41" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_158" type="standard" depart="74.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_159" type="standard" depart="75.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_160" type="standard" depart="75.35" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_161" type="standard" depart="75.86" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_162" type="standard" depart="76.08" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_163" type="standard" depart="77.06" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_164" type="standard" depart="78.01" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_165" type="standard" depart="78.46" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_166" type="standard" depart="78.47" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_167" type="standard" depart="78.49" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_168" type="standard" depart="78.61" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_169" type="standard" depart="79.02" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_170" type="standard" depart="79.09" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_171" type="standard" depart="80.56" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_172" type="standard" depart="80.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_173" type="standard" depart="82.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_174" type="standard" depart="82.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_175" type="standard" depart="83.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_176" type="standard" depart="84.33" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_177" type="standard" depart="88.42" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_178" type="standard" depart="91.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_179" type="standard" depart="91.93" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_180" type="standard" depart="92.06" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_181" type="standard" depart="92.10" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_182" type="standard" depart="92.21" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_183" type="standard" depart="94.10" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_184" type="standard" depart="95.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_185" type="standard" depart="95.57" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_186" type="standard" depart="95.57" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_187" type="standard" depart="95.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_188" type="standard" depart="98.04" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_189" type="standard" depart="98.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_190" type="standard" depart="100.43" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_191" type="standard" depart="100.66" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_192" type="standard" depart="101.80" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_193" type="standard" depart="101.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_194" type="standard" depart="102.53" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_195" type="standard" depart="103.05" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_196" type="standard" depart="103.27" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_197" type="standard" depart="103.28" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_198" type="standard" depart="103.75" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_199" type="standard" depart="105.86" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_200" type="standard" depart="105.99" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_201" type="standard" depart="105.99" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_202" type="standard" depart="106.23" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_203" type="standard" depart="107.92" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_204" type="standard" depart="107.92" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_205" type="standard" depart="108.39" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_206" type="standard" depart="109.14" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_207" type="standard" depart="109.23" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_208" type="standard" depart="109.43" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_209" type="standard" depart="110.04" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_210" type="standard" depart="110.84" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_211" type="standard" depart="111.48" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_212" type="standard" depart="112.14" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_213" type="standard" depart="113.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_214" type="standard" depart="114.43" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_215" type="standard" depart="114.75" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_216" type="standard" depart="115.08" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_217" type="standard" depart="115.71" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_218" type="standard" depart="116.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_219" type="standard" depart="116.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_220" type="standard" depart="118.83" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_221" type="standard" depart="119.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_222" type="standard" depart="119.90" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_223" type="standard" depart="122.43" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_224" type="standard" depart="122.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_225" type="standard" depart="123.04" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_226" type="standard" depart="123.12" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_227" type="standard" depart="123.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_228" type="standard" depart="124.59" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_229" type="standard" depart="124.59" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_230" type="standard" depart="125.88" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_231" type="standard" depart="127.16" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_232" type="standard" depart="131.69" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_233" type="standard" depart="131.74" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_234" type="standard" depart="132.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_235" type="standard" depart="134.41" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_236" type="standard" depart="134.63" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_237" type="standard" depart="135.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_238" type="standard" depart="137.30" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_239" type="standard" depart="137.32" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_240" type="standard" depart="137.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_241" type="standard" depart="138.57" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_242" type="standard" depart="140.92" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_243" type="standard" depart="141.32" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_244" type="standard" depart="142.51" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_245" type="standard" depart="143.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_246" type="standard" depart="147.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_247" type="standard" depart="147.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_248" type="standard" depart="147.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_249" type="standard" depart="148.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_250" type="standard" depart="148.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_251" type="standard" depart="148.64" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_252" type="standard" depart="149.44" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_253" type="standard" depart="150.12" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_254" type="standard" depart="150.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_255" type="standard" depart="150.65" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_256" type="standard" depart="150.82" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_257" type="standard" depart="151.39" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_258" type="standard" depart="151.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_259" type="standard" depart="151.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_260" type="standard" depart="151.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_261" type="standard" depart="152.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_262" type="standard" depart="152.57" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_263" type="standard" depart="152.66" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_264" type="standard" depart="152.68" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_265" type="standard" depart="153.09" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_266" type="standard" depart="153.98" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_267" type="standard" depart="154.42" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_268" type="standard" depart="154.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_269" type="standard" depart="154.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_270" type="standard" depart="156.99" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_271" type="standard" depart="158.59" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_272" type="standard" depart="160.03" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_273" type="standard" depart="160.06" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_274" type="standard" depart="160.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_275" type="standard" depart="160.58" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_276" type="standard" depart="160.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_277" type="standard" depart="160.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_278" type="standard" depart="161.02" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_279" type="standard" depart="162.26" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_280" type="standard" depart="162.37" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_281" type="standard" depart="162.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_282" type="standard" depart="163.88" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_283" type="standard" depart="164.05" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_284" type="standard" depart="165.10" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_285" type="standard" depart="165.32" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_286" type="standard" depart="166.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_287" type="standard" depart="166.45" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_288" type="standard" depart="167.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_289" type="standard" depart="167.87" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_290" type="standard" depart="167.97" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_291" type="standard" depart="168.85" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_292" type="standard" depart="168.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_293" type="standard" depart="169.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_294" type="standard" depart="169.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_295" type="standard" depart="169.69" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_296" type="standard" depart="174.87" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_297" type="standard" depart="175.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_298" type="standard" depart="175.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_299" type="standard" depart="175.25" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_300" type="standard" depart="175.25" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_301" type="standard" depart="175.36" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_302" type="standard" depart="175.36" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_303" type="standard" depart="179.14" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_304" type="standard" depart="179.53" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_305" type="standard" depart="179.54" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_306" type="standard" depart="179.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_307" type="standard" depart="182.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_308" type="standard" depart="183.41" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_309" type="standard" depart="184.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_310" type="standard" depart="184.72" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_311" type="standard" depart="184.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_312" type="standard" depart="185.51" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_313" type="standard" depart="186.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_314" type="standard" depart="187.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_315" type="standard" depart="187.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_316" type="standard" depart="187.31" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_317" type="standard" depart="187.32" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_318" type="standard" depart="187.32" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_319" type="standard" depart="187.33" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_320" type="standard" depart="187.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_321" type="standard" depart="188.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_322" type="standard" depart="189.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_323" type="standard" depart="190.04" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_324" type="standard" depart="191.15" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_325" type="standard" depart="191.16" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_326" type="standard" depart="192.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_327" type="standard" depart="192.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_328" type="standard" depart="192.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_329" type="standard" depart="192.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_330" type="standard" depart="194.06" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_331" type="standard" depart="194.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_332" type="standard" depart="194.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_333" type="standard" depart="195.00" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_334" type="standard" depart="195.14" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_335" type="standard" depart="196.08" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_336" type="standard" depart="196.09" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_337" type="standard" depart="196.49" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_338" type="standard" depart="196.50" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_339" type="standard" depart="197.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_340" type="standard" depart="199.07" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_341" type="standard" depart="202.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_342" type="standard" depart="202.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_343" type="standard" depart="202.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_344" type="standard" depart="202.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_345" type="standard" depart="202.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_346" type="standard" depart="202.66" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_347" type="standard" depart="204.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_348" type="standard" depart="204.95" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_349" type="standard" depart="205.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_350" type="standard" depart="206.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_351" type="standard" depart="206.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_352" type="standard" depart="206.45" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_353" type="standard" depart="206.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_354" type="standard" depart="207.34" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_355" type="standard" depart="207.66" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_356" type="standard" depart="207.82" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_357" type="standard" depart="207.98" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_358" type="standard" depart="208.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_359" type="standard" depart="209.69" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_360" type="standard" depart="210.45" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_361" type="standard" depart="211.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_362" type="standard" depart="211.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_363" type="standard" depart="213.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_364" type="standard" depart="213.17" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_365" type="standard" depart="213.67" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_366" type="standard" depart="214.15" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_367" type="standard" depart="214.29" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_368" type="standard" depart="216.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_369" type="standard" depart="216.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_370" type="standard" depart="216.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_371" type="standard" depart="217.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_372" type="standard" depart="217.38" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_373" type="standard" depart="217.44" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_374" type="standard" depart="217.52" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_375" type="standard" depart="217.77" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_376" type="standard" depart="217.90" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_377" type="standard" depart="218.48" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_378" type="standard" depart="218.60" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_379" type="standard" depart="218.60" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_380" type="standard" depart="218.98" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_381" type="standard" depart="219.69" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_382" type="standard" depart="219.70" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_383" type="standard" depart="220.70" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_384" type="standard" depart="221.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_385" type="standard" depart="221.04" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_386" type="standard" depart="221.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_387" type="standard" depart="221.74" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_388" type="standard" depart="222.30" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_389" type="standard" depart="223.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_390" type="standard" depart="225.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_391" type="standard" depart="227.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_392" type="standard" depart="228.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_393" type="standard" depart="229.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_394" type="standard" depart="229.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_395" type="standard" depart="229.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_396" type="standard" depart="229.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_397" type="standard" depart="230.40" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_398" type="standard" depart="230.44" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_399" type="standard" depart="230.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_400" type="standard" depart="230.64" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_401" type="standard" depart="231.68" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_402" type="standard" depart="231.95" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_403" type="standard" depart="231.96" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_404" type="standard" depart="232.62" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_405" type="standard" depart="234.19" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_406" type="standard" depart="234.33" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_407" type="standard" depart="236.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_408" type="standard" depart="238.01" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_409" type="standard" depart="238.36" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_410" type="standard" depart="238.87" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_411" type="standard" depart="240.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_412" type="standard" depart="240.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_413" type="standard" depart="241.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_414" type="standard" depart="241.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_415" type="standard" depart="241.73" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_416" type="standard" depart="242.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_417" type="standard" depart="243.36" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_418" type="standard" depart="244.48" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_419" type="standard" depart="245.22" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_420" type="standard" depart="245.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_421" type="standard" depart="246.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_422" type="standard" depart="247.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_423" type="standard" depart="247.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_424" type="standard" depart="247.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_425" type="standard" depart="249.03" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_426" type="standard" depart="250.26" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_427" type="standard" depart="250.44" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_428" type="standard" depart="250.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_429" type="standard" depart="251.33" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_430" type="standard" depart="251.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_431" type="standard" depart="252.10" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_432" type="standard" depart="252.10" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_433" type="standard" depart="253.91" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_434" type="standard" depart="254.24" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_435" type="standard" depart="254.50" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_436" type="standard" depart="255.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_437" type="standard" depart="255.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_438" type="standard" depart="255.93" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_439" type="standard" depart="255.93" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_440" type="standard" depart="256.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_441" type="standard" depart="256.84" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_442" type="standard" depart="257.64" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_443" type="standard" depart="257.75" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_444" type="standard" depart="257.75" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_445" type="standard" depart="258.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_446" type="standard" depart="258.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_447" type="standard" depart="258.74" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_448" type="standard" depart="259.11" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_449" type="standard" depart="259.12" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_450" type="standard" depart="259.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_451" type="standard" depart="259.26" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_452" type="standard" depart="260.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_453" type="standard" depart="260.35" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_454" type="standard" depart="260.51" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_455" type="standard" depart="260.51" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_456" type="standard" depart="260.83" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_457" type="standard" depart="261.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_458" type="standard" depart="262.92" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_459" type="standard" depart="263.75" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_460" type="standard" depart="264.65" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_461" type="standard" depart="264.65" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_462" type="standard" depart="264.74" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_463" type="standard" depart="265.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_464" type="standard" depart="265.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_465" type="standard" depart="265.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_466" type="standard" depart="265.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_467" type="standard" depart="265.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_468" type="standard" depart="265.87" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_469" type="standard" depart="266.15" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_470" type="standard" depart="266.51" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_471" type="standard" depart="266.67" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_472" type="standard" depart="266.91" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_473" type="standard" depart="267.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_474" type="standard" depart="267.81" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_475" type="standard" depart="268.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_476" type="standard" depart="268.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_477" type="standard" depart="268.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_478" type="standard" depart="269.96" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_479" type="standard" depart="269.96" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_480" type="standard" depart="270.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_481" type="standard" depart="270.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_482" type="standard" depart="270.61" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_483" type="standard" depart="270.77" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_484" type="standard" depart="270.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_485" type="standard" depart="271.22" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_486" type="standard" depart="271.93" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_487" type="standard" depart="271.93" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_488" type="standard" depart="272.68" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_489" type="standard" depart="272.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_490" type="standard" depart="272.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_491" type="standard" depart="273.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_492" type="standard" depart="273.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_493" type="standard" depart="273.98" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_494" type="standard" depart="274.16" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_495" type="standard" depart="274.84" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_496" type="standard" depart="274.91" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_497" type="standard" depart="275.88" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_498" type="standard" depart="275.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_499" type="standard" depart="276.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_500" type="standard" depart="276.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_501" type="standard" depart="276.30" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_502" type="standard" depart="276.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_503" type="standard" depart="276.67" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_504" type="standard" depart="276.68" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_505" type="standard" depart="276.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_506" type="standard" depart="277.69" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_507" type="standard" depart="280.09" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_508" type="standard" depart="280.14" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_509" type="standard" depart="280.23" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_510" type="standard" depart="280.23" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_511" type="standard" depart="280.49" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_512" type="standard" depart="280.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_513" type="standard" depart="280.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_514" type="standard" depart="281.03" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_515" type="standard" depart="282.42" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_516" type="standard" depart="282.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_517" type="standard" depart="282.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_518" type="standard" depart="284.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_519" type="standard" depart="284.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_520" type="standard" depart="284.88" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_521" type="standard" depart="285.62" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_522" type="standard" depart="286.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_523" type="standard" depart="287.36" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_524" type="standard" depart="289.06" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_525" type="standard" depart="290.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_526" type="standard" depart="291.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_527" type="standard" depart="291.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_528" type="standard" depart="291.33" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_529" type="standard" depart="291.85" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_530" type="standard" depart="293.72" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_531" type="standard" depart="293.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_532" type="standard" depart="294.83" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_533" type="standard" depart="296.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_534" type="standard" depart="297.99" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_535" type="standard" depart="298.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_536" type="standard" depart="298.19" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_537" type="standard" depart="298.19" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_538" type="standard" depart="298.22" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_539" type="standard" depart="298.56" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_540" type="standard" depart="298.83" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_541" type="standard" depart="299.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_542" type="standard" depart="300.00" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_543" type="standard" depart="300.00" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_544" type="standard" depart="300.00" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_545" type="standard" depart="300.04" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_546" type="standard" depart="300.04" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_547" type="standard" depart="300.08" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_548" type="standard" depart="300.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_549" type="standard" depart="300.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_550" type="standard" depart="300.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_551" type="standard" depart="301.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_552" type="standard" depart="301.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_553" type="standard" depart="302.33" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_554" type="standard" depart="303.12" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_555" type="standard" depart="303.38" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_556" type="standard" depart="304.11" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_557" type="standard" depart="304.51" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_558" type="standard" depart="305.84" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_559" type="standard" depart="306.10" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_560" type="standard" depart="306.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_561" type="standard" depart="306.77" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_562" type="standard" depart="306.85" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_563" type="standard" depart="307.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_564" type="standard" depart="309.71" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_565" type="standard" depart="310.38" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_566" type="standard" depart="310.54" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_567" type="standard" depart="311.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_568" type="standard" depart="312.01" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_569" type="standard" depart="312.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_570" type="standard" depart="312.56" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_571" type="standard" depart="317.77" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_572" type="standard" depart="317.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_573" type="standard" depart="317.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_574" type="standard" depart="318.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_575" type="standard" depart="318.12" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_576" type="standard" depart="320.73" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_577" type="standard" depart="321.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_578" type="standard" depart="321.25" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_579" type="standard" depart="321.25" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_580" type="standard" depart="321.37" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_581" type="standard" depart="322.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_582" type="standard" depart="322.07" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_583" type="standard" depart="322.57" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_584" type="standard" depart="323.43" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_585" type="standard" depart="323.57" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_586" type="standard" depart="323.67" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_587" type="standard" depart="323.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_588" type="standard" depart="323.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_589" type="standard" depart="324.31" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_590" type="standard" depart="324.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_591" type="standard" depart="328.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_592" type="standard" depart="329.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_593" type="standard" depart="329.32" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_594" type="standard" depart="331.19" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_595" type="standard" depart="331.38" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_596" type="standard" depart="331.40" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_597" type="standard" depart="331.56" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_598" type="standard" depart="331.99" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_599" type="standard" depart="332.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_600" type="standard" depart="332.43" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_601" type="standard" depart="332.49" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_602" type="standard" depart="332.62" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_603" type="standard" depart="334.23" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_604" type="standard" depart="334.47" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_605" type="standard" depart="334.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_606" type="standard" depart="334.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_607" type="standard" depart="336.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_608" type="standard" depart="339.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_609" type="standard" depart="340.11" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_610" type="standard" depart="340.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_611" type="standard" depart="340.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_612" type="standard" depart="340.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_613" type="standard" depart="340.93" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_614" type="standard" depart="342.46" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_615" type="standard" depart="343.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_616" type="standard" depart="343.98" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_617" type="standard" depart="344.89" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_618" type="standard" depart="347.01" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_619" type="standard" depart="347.58" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_620" type="standard" depart="347.80" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_621" type="standard" depart="347.91" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_622" type="standard" depart="348.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_623" type="standard" depart="349.11" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_624" type="standard" depart="349.23" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_625" type="standard" depart="349.92" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_626" type="standard" depart="353.14" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_627" type="standard" depart="353.40" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_628" type="standard" depart="354.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_629" type="standard" depart="356.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_630" type="standard" depart="358.62" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_631" type="standard" depart="359.56" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_632" type="standard" depart="359.56" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_633" type="standard" depart="359.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_634" type="standard" depart="360.51" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_635" type="standard" depart="361.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_636" type="standard" depart="362.28" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_637" type="standard" depart="362.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_638" type="standard" depart="364.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_639" type="standard" depart="367.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_640" type="standard" depart="368.26" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_641" type="standard" depart="372.86" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_642" type="standard" depart="373.25" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_643" type="standard" depart="373.46" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_644" type="standard" depart="373.92" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_645" type="standard" depart="374.15" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_646" type="standard" depart="374.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_647" type="standard" depart="375.52" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_648" type="standard" depart="375.77" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_649" type="standard" depart="377.48" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_650" type="standard" depart="379.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_651" type="standard" depart="379.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_652" type="standard" depart="379.73" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_653" type="standard" depart="379.82" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_654" type="standard" depart="380.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_655" type="standard" depart="380.73" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_656" type="standard" depart="384.25" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_657" type="standard" depart="386.23" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_658" type="standard" depart="386.88" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_659" type="standard" depart="388.63" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_660" type="standard" depart="389.23" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_661" type="standard" depart="389.33" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_662" type="standard" depart="389.44" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_663" type="standard" depart="391.33" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_664" type="standard" depart="391.38" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_665" type="standard" depart="392.09" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_666" type="standard" depart="392.37" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_667" type="standard" depart="392.93" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_668" type="standard" depart="393.97" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_669" type="standard" depart="393.97" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_670" type="standard" depart="394.32" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_671" type="standard" depart="395.92" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_672" type="standard" depart="397.13" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_673" type="standard" depart="397.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_674" type="standard" depart="397.80" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_675" type="standard" depart="397.80" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_676" type="standard" depart="398.32" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_677" type="standard" depart="399.16" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_678" type="standard" depart="401.17" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_679" type="standard" depart="403.54" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_680" type="standard" depart="404.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_681" type="standard" depart="404.29" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_682" type="standard" depart="404.52" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_683" type="standard" depart="405.07" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_684" type="standard" depart="405.36" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_685" type="standard" depart="407.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_686" type="standard" depart="407.71" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_687" type="standard" depart="410.46" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_688" type="standard" depart="411.15" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_689" type="standard" depart="411.67" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_690" type="standard" depart="412.27" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_691" type="standard" depart="412.71" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_692" type="standard" depart="415.47" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_693" type="standard" depart="415.85" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_694" type="standard" depart="416.04" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_695" type="standard" depart="418.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_696" type="standard" depart="422.16" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_697" type="standard" depart="422.78" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_698" type="standard" depart="423.04" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_699" type="standard" depart="423.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_700" type="standard" depart="423.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_701" type="standard" depart="423.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_702" type="standard" depart="423.08" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_703" type="standard" depart="423.17" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_704" type="standard" depart="423.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_705" type="standard" depart="424.51" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_706" type="standard" depart="425.36" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_707" type="standard" depart="426.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_708" type="standard" depart="426.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_709" type="standard" depart="426.83" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_710" type="standard" depart="428.43" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_711" type="standard" depart="428.52" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_712" type="standard" depart="428.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_713" type="standard" depart="429.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_714" type="standard" depart="429.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_715" type="standard" depart="430.66" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_716" type="standard" depart="436.17" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_717" type="standard" depart="436.70" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_718" type="standard" depart="436.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_719" type="standard" depart="436.88" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_720" type="standard" depart="437.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_721" type="standard" depart="438.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_722" type="standard" depart="441.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_723" type="standard" depart="441.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_724" type="standard" depart="443.74" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_725" type="standard" depart="444.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_726" type="standard" depart="444.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_727" type="standard" depart="444.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_728" type="standard" depart="444.51" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_729" type="standard" depart="444.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_730" type="standard" depart="445.69" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_731" type="standard" depart="445.91" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_732" type="standard" depart="446.10" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_733" type="standard" depart="447.61" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_734" type="standard" depart="448.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_735" type="standard" depart="449.55" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_736" type="standard" depart="450.67" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_737" type="standard" depart="450.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_738" type="standard" depart="452.77" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_739" type="standard" depart="453.08" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_740" type="standard" depart="453.73" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_741" type="standard" depart="457.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_742" type="standard" depart="457.68" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_743" type="standard" depart="457.80" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_744" type="standard" depart="457.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_745" type="standard" depart="458.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_746" type="standard" depart="458.79" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_747" type="standard" depart="458.84" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_748" type="standard" depart="459.70" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_749" type="standard" depart="460.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_750" type="standard" depart="462.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_751" type="standard" depart="463.14" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_752" type="standard" depart="463.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_753" type="standard" depart="463.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_754" type="standard" depart="463.91" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_755" type="standard" depart="464.12" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_756" type="standard" depart="464.12" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_757" type="standard" depart="464.13" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_758" type="standard" depart="464.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_759" type="standard" depart="464.35" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_760" type="standard" depart="464.35" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_761" type="standard" depart="464.57" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_762" type="standard" depart="464.62" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_763" type="standard" depart="464.62" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_764" type="standard" depart="465.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_765" type="standard" depart="467.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_766" type="standard" depart="468.21" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_767" type="standard" depart="470.78" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_768" type="standard" depart="471.01" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_769" type="standard" depart="471.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_770" type="standard" depart="471.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_771" type="standard" depart="471.95" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_772" type="standard" depart="472.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_773" type="standard" depart="474.30" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_774" type="standard" depart="474.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_775" type="standard" depart="475.36" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_776" type="standard" depart="475.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_777" type="standard" depart="475.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_778" type="standard" depart="475.68" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_779" type="standard" depart="475.82" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_780" type="standard" depart="476.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_781" type="standard" depart="476.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_782" type="standard" depart="476.29" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_783" type="standard" depart="476.32" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_784" type="standard" depart="476.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_785" type="standard" depart="476.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_786" type="standard" depart="477.33" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_787" type="standard" depart="478.26" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_788" type="standard" depart="478.80" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_789" type="standard" depart="479.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_790" type="standard" depart="480.32" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_791" type="standard" depart="480.55" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_792" type="standard" depart="480.86" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_793" type="standard" depart="480.86" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_794" type="standard" depart="481.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_795" type="standard" depart="481.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_796" type="standard" depart="481.42" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_797" type="standard" depart="481.52" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_798" type="standard" depart="483.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_799" type="standard" depart="484.21" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_800" type="standard" depart="484.39" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_801" type="standard" depart="485.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_802" type="standard" depart="485.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_803" type="standard" depart="486.86" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_804" type="standard" depart="488.12" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_805" type="standard" depart="488.47" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_806" type="standard" depart="489.59" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_807" type="standard" depart="491.52" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_808" type="standard" depart="491.62" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_809" type="standard" depart="493.80" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_810" type="standard" depart="495.73" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_811" type="standard" depart="496.12" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_812" type="standard" depart="496.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_813" type="standard" depart="496.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_814" type="standard" depart="496.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_815" type="standard" depart="496.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_816" type="standard" depart="497.48" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_817" type="standard" depart="497.75" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_818" type="standard" depart="497.78" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_819" type="standard" depart="498.38" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_820" type="standard" depart="498.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_821" type="standard" depart="502.83" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_822" type="standard" depart="503.33" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_823" type="standard" depart="504.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_824" type="standard" depart="504.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_825" type="standard" depart="504.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_826" type="standard" depart="504.59" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_827" type="standard" depart="504.89" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_828" type="standard" depart="505.20" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_829" type="standard" depart="505.20" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_830" type="standard" depart="505.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_831" type="standard" depart="505.69" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_832" type="standard" depart="506.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_833" type="standard" depart="506.93" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_834" type="standard" depart="506.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_835" type="standard" depart="508.15" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_836" type="standard" depart="509.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_837" type="standard" depart="509.22" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_838" type="standard" depart="509.70" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_839" type="standard" depart="509.70" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_840" type="standard" depart="510.56" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_841" type="standard" depart="510.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_842" type="standard" depart="512.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_843" type="standard" depart="512.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_844" type="standard" depart="512.50" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_845" type="standard" depart="512.50" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_846" type="standard" depart="512.59" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_847" type="standard" depart="512.60" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_848" type="standard" depart="512.89" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_849" type="standard" depart="514.53" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_850" type="standard" depart="515.75" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_851" type="standard" depart="517.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_852" type="standard" depart="517.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_853" type="standard" depart="520.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_854" type="standard" depart="520.66" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_855" type="standard" depart="523.16" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_856" type="standard" depart="524.98" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_857" type="standard" depart="525.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_858" type="standard" depart="525.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_859" type="standard" depart="525.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_860" type="standard" depart="525.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_861" type="standard" depart="525.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_862" type="standard" depart="526.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_863" type="standard" depart="526.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_864" type="standard" depart="528.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_865" type="standard" depart="528.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_866" type="standard" depart="528.53" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_867" type="standard" depart="529.15" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_868" type="standard" depart="530.08" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_869" type="standard" depart="530.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_870" type="standard" depart="531.40" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_871" type="standard" depart="531.58" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_872" type="standard" depart="532.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_873" type="standard" depart="533.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_874" type="standard" depart="533.78" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_875" type="standard" depart="538.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_876" type="standard" depart="539.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_877" type="standard" depart="539.62" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_878" type="standard" depart="539.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_879" type="standard" depart="539.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_880" type="standard" depart="540.13" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_881" type="standard" depart="540.24" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_882" type="standard" depart="540.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_883" type="standard" depart="545.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_884" type="standard" depart="548.58" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_885" type="standard" depart="550.57" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_886" type="standard" depart="553.50" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_887" type="standard" depart="554.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_888" type="standard" depart="556.26" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_889" type="standard" depart="556.72" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_890" type="standard" depart="557.22" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_891" type="standard" depart="557.50" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_892" type="standard" depart="557.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_893" type="standard" depart="557.92" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_894" type="standard" depart="559.86" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_895" type="standard" depart="560.17" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_896" type="standard" depart="560.18" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_897" type="standard" depart="561.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_898" type="standard" depart="561.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_899" type="standard" depart="562.16" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_900" type="standard" depart="563.78" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_901" type="standard" depart="563.79" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_902" type="standard" depart="564.08" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_903" type="standard" depart="565.04" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_904" type="standard" depart="567.10" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_905" type="standard" depart="567.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_906" type="standard" depart="568.24" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_907" type="standard" depart="568.42" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_908" type="standard" depart="569.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_909" type="standard" depart="569.22" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_910" type="standard" depart="570.12" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_911" type="standard" depart="570.14" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_912" type="standard" depart="570.21" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_913" type="standard" depart="570.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_914" type="standard" depart="570.82" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_915" type="standard" depart="571.57" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_916" type="standard" depart="572.13" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_917" type="standard" depart="572.22" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_918" type="standard" depart="573.54" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_919" type="standard" depart="575.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_920" type="standard" depart="577.16" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_921" type="standard" depart="577.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_922" type="standard" depart="579.21" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_923" type="standard" depart="582.50" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_924" type="standard" depart="583.15" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_925" type="standard" depart="583.90" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_926" type="standard" depart="585.95" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_927" type="standard" depart="586.15" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_928" type="standard" depart="587.49" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_929" type="standard" depart="587.59" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_930" type="standard" depart="587.75" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_931" type="standard" depart="588.29" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_932" type="standard" depart="588.55" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_933" type="standard" depart="588.58" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_934" type="standard" depart="588.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_935" type="standard" depart="588.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_936" type="standard" depart="588.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_937" type="standard" depart="588.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_938" type="standard" depart="589.98" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_939" type="standard" depart="591.19" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_940" type="standard" depart="591.49" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_941" type="standard" depart="591.75" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_942" type="standard" depart="591.75" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_943" type="standard" depart="591.88" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_944" type="standard" depart="591.88" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_945" type="standard" depart="594.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_946" type="standard" depart="594.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_947" type="standard" depart="594.51" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_948" type="standard" depart="594.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_949" type="standard" depart="594.75" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_950" type="standard" depart="594.89" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_951" type="standard" depart="595.34" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_952" type="standard" depart="596.48" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_953" type="standard" depart="596.59" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_954" type="standard" depart="597.20" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_955" type="standard" depart="597.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_956" type="standard" depart="598.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_957" type="standard" depart="598.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_958" type="standard" depart="598.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_959" type="standard" depart="599.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_960" type="standard" depart="599.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_961" type="standard" depart="599.42" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_962" type="standard" depart="599.49" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_963" type="standard" depart="599.90" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_964" type="standard" depart="599.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_965" type="standard" depart="599.99" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_966" type="standard" depart="599.99" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_967" type="standard" depart="600.00" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_968" type="standard" depart="600.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_969" type="standard" depart="600.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_970" type="standard" depart="600.08" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_971" type="standard" depart="600.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_972" type="standard" depart="600.35" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_973" type="standard" depart="601.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_974" type="standard" depart="601.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_975" type="standard" depart="601.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_976" type="standard" depart="601.80" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_977" type="standard" depart="601.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_978" type="standard" depart="602.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_979" type="standard" depart="602.26" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_980" type="standard" depart="602.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_981" type="standard" depart="602.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_982" type="standard" depart="602.94" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_983" type="standard" depart="603.98" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_984" type="standard" depart="604.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_985" type="standard" depart="604.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_986" type="standard" depart="605.75" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_987" type="standard" depart="605.92" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_988" type="standard" depart="605.92" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_989" type="standard" depart="606.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_990" type="standard" depart="606.19" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_991" type="standard" depart="606.62" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_992" type="standard" depart="611.04" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_993" type="standard" depart="611.04" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_994" type="standard" depart="611.35" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_995" type="standard" depart="611.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_996" type="standard" depart="611.83" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_997" type="standard" depart="612.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_998" type="standard" depart="612.59" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_999" type="standard" depart="613.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1000" type="standard" depart="614.17" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1001" type="standard" depart="616.28" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1002" type="standard" depart="617.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1003" type="standard" depart="620.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1004" type="standard" depart="626.96" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1005" type="standard" depart="627.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1006" type="standard" depart="628.29" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1007" type="standard" depart="628.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1008" type="standard" depart="628.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1009" type="standard" depart="629.83" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1010" type="standard" depart="630.38" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1011" type="standard" depart="630.38" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1012" type="standard" depart="633.32" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1013" type="standard" depart="633.64" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1014" type="standard" depart="635.76" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1015" type="standard" depart="635.94" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1016" type="standard" depart="636.93" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1017" type="standard" depart="637.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1018" type="standard" depart="638.71" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1019" type="standard" depart="638.76" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1020" type="standard" depart="639.96" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1021" type="standard" depart="640.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1022" type="standard" depart="640.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1023" type="standard" depart="640.42" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1024" type="standard" depart="641.66" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1025" type="standard" depart="642.14" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1026" type="standard" depart="643.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1027" type="standard" depart="645.76" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1028" type="standard" depart="645.93" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1029" type="standard" depart="645.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1030" type="standard" depart="647.77" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1031" type="standard" depart="647.91" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1032" type="standard" depart="647.99" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1033" type="standard" depart="649.30" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1034" type="standard" depart="650.08" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1035" type="standard" depart="650.25" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1036" type="standard" depart="652.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1037" type="standard" depart="653.01" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1038" type="standard" depart="653.05" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1039" type="standard" depart="653.43" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1040" type="standard" depart="656.91" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1041" type="standard" depart="657.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1042" type="standard" depart="657.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1043" type="standard" depart="657.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1044" type="standard" depart="659.18" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1045" type="standard" depart="659.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1046" type="standard" depart="659.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1047" type="standard" depart="660.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1048" type="standard" depart="661.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1049" type="standard" depart="662.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1050" type="standard" depart="662.50" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1051" type="standard" depart="663.34" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1052" type="standard" depart="664.19" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1053" type="standard" depart="665.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1054" type="standard" depart="666.56" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1055" type="standard" depart="669.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1056" type="standard" depart="669.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1057" type="standard" depart="670.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1058" type="standard" depart="670.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1059" type="standard" depart="670.57" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1060" type="standard" depart="670.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1061" type="standard" depart="671.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1062" type="standard" depart="672.14" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1063" type="standard" depart="672.35" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1064" type="standard" depart="672.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1065" type="standard" depart="672.98" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1066" type="standard" depart="673.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1067" type="standard" depart="673.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1068" type="standard" depart="673.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1069" type="standard" depart="673.57" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1070" type="standard" depart="673.91" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1071" type="standard" depart="675.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1072" type="standard" depart="676.35" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1073" type="standard" depart="678.09" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1074" type="standard" depart="678.37" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1075" type="standard" depart="678.39" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1076" type="standard" depart="678.64" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1077" type="standard" depart="678.77" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1078" type="standard" depart="679.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1079" type="standard" depart="682.49" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1080" type="standard" depart="683.46" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1081" type="standard" depart="684.28" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1082" type="standard" depart="684.35" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1083" type="standard" depart="684.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1084" type="standard" depart="684.83" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1085" type="standard" depart="686.21" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1086" type="standard" depart="687.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1087" type="standard" depart="689.29" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1088" type="standard" depart="691.60" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1089" type="standard" depart="691.89" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1090" type="standard" depart="691.92" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1091" type="standard" depart="692.06" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1092" type="standard" depart="693.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1093" type="standard" depart="693.49" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1094" type="standard" depart="693.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1095" type="standard" depart="693.95" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1096" type="standard" depart="694.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1097" type="standard" depart="694.35" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1098" type="standard" depart="694.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1099" type="standard" depart="694.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1100" type="standard" depart="695.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1101" type="standard" depart="695.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1102" type="standard" depart="695.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1103" type="standard" depart="697.34" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1104" type="standard" depart="697.52" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1105" type="standard" depart="697.75" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1106" type="standard" depart="698.21" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1107" type="standard" depart="698.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1108" type="standard" depart="700.10" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1109" type="standard" depart="701.87" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1110" type="standard" depart="704.32" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1111" type="standard" depart="704.44" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1112" type="standard" depart="705.10" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1113" type="standard" depart="705.18" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1114" type="standard" depart="705.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1115" type="standard" depart="705.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1116" type="standard" depart="706.62" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1117" type="standard" depart="707.24" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1118" type="standard" depart="708.41" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1119" type="standard" depart="708.53" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1120" type="standard" depart="709.50" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1121" type="standard" depart="709.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1122" type="standard" depart="709.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1123" type="standard" depart="709.65" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1124" type="standard" depart="710.61" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1125" type="standard" depart="711.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1126" type="standard" depart="712.24" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1127" type="standard" depart="713.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1128" type="standard" depart="713.38" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1129" type="standard" depart="714.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1130" type="standard" depart="714.39" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1131" type="standard" depart="715.23" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1132" type="standard" depart="715.78" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1133" type="standard" depart="716.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1134" type="standard" depart="716.36" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1135" type="standard" depart="717.76" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1136" type="standard" depart="718.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1137" type="standard" depart="718.34" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1138" type="standard" depart="718.65" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1139" type="standard" depart="719.84" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_1140" type="standard" depart="720.93" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1141" type="standard" depart="720.93" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1142" type="standard" depart="721.06" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1143" type="standard" depart="722.23" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1144" type="standard" depart="722.35" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_1145" type="standard" depart="724.24" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1146" type="standard" depart="724.33" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1147" type="standard" depart="726.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1148" type="standard" depart="726.61" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1149" type="standard" depart="726.80" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1150" type="standard" depart="726.80" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1151" type="standard" depart="726.88" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1152" type="standard" depart="727.86" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1153" type="standard" depart="728.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1154" type="standard" depart="731.36" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1155" type="standard" depart="731.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1156" type="standard" depart="732.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1157" type="standard" depart="732.44" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1158" type="standard" depart="733.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1159" type="standard" depart="734.19" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1160" type="standard" depart="735.53" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1161" type="standard" depart="735.76" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1162" type="standard" depart="736.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1163" type="standard" depart="737.01" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1164" type="standard" depart="737.49" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1165" type="standard" depart="738.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1166" type="standard" depart="738.26" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1167" type="standard" depart="741.57" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1168" type="standard" depart="742.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1169" type="standard" depart="744.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1170" type="standard" depart="745.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1171" type="standard" depart="745.68" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1172" type="standard" depart="746.16" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1173" type="standard" depart="746.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1174" type="standard" depart="746.48" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_1175" type="standard" depart="746.51" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1176" type="standard" depart="746.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1177" type="standard" depart="747.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1178" type="standard" depart="747.69" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1179" type="standard" depart="747.70" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1180" type="standard" depart="747.71" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1181" type="standard" depart="748.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1182" type="standard" depart="749.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1183" type="standard" depart="750.80" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1184" type="standard" depart="751.29" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1185" type="standard" depart="751.36" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1186" type="standard" depart="751.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1187" type="standard" depart="751.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1188" type="standard" depart="751.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1189" type="standard" depart="753.01" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1190" type="standard" depart="753.47" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1191" type="standard" depart="754.04" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1192" type="standard" depart="754.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1193" type="standard" depart="754.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1194" type="standard" depart="756.20" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1195" type="standard" depart="756.97" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1196" type="standard" depart="756.98" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1197" type="standard" depart="756.98" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1198" type="standard" depart="757.05" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1199" type="standard" depart="758.23" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1200" type="standard" depart="758.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1201" type="standard" depart="758.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1202" type="standard" depart="758.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1203" type="standard" depart="759.38" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1204" type="standard" depart="759.95" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1205" type="standard" depart="761.86" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1206" type="standard" depart="762.40" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1207" type="standard" depart="764.30" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1208" type="standard" depart="767.99" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1209" type="standard" depart="768.18" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1210" type="standard" depart="769.39" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1211" type="standard" depart="770.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1212" type="standard" depart="771.35" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1213" type="standard" depart="772.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1214" type="standard" depart="772.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1215" type="standard" depart="773.31" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1216" type="standard" depart="776.62" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1217" type="standard" depart="778.91" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1218" type="standard" depart="778.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1219" type="standard" depart="778.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1220" type="standard" depart="780.70" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1221" type="standard" depart="781.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1222" type="standard" depart="781.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1223" type="standard" depart="783.15" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1224" type="standard" depart="784.06" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1225" type="standard" depart="784.21" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1226" type="standard" depart="784.26" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1227" type="standard" depart="785.20" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1228" type="standard" depart="785.29" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1229" type="standard" depart="785.82" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1230" type="standard" depart="786.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1231" type="standard" depart="786.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1232" type="standard" depart="787.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1233" type="standard" depart="788.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1234" type="standard" depart="788.59" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1235" type="standard" depart="789.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1236" type="standard" depart="789.73" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1237" type="standard" depart="790.30" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1238" type="standard" depart="790.30" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1239" type="standard" depart="790.45" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1240" type="standard" depart="790.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1241" type="standard" depart="793.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1242" type="standard" depart="793.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1243" type="standard" depart="794.08" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1244" type="standard" depart="794.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1245" type="standard" depart="794.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1246" type="standard" depart="794.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1247" type="standard" depart="797.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1248" type="standard" depart="797.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1249" type="standard" depart="798.87" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1250" type="standard" depart="799.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1251" type="standard" depart="799.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1252" type="standard" depart="800.13" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1253" type="standard" depart="801.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1254" type="standard" depart="802.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1255" type="standard" depart="803.65" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1256" type="standard" depart="805.52" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1257" type="standard" depart="805.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1258" type="standard" depart="805.63" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1259" type="standard" depart="806.19" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1260" type="standard" depart="806.19" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1261" type="standard" depart="806.76" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1262" type="standard" depart="806.93" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1263" type="standard" depart="807.36" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1264" type="standard" depart="808.35" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1265" type="standard" depart="809.36" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1266" type="standard" depart="809.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1267" type="standard" depart="810.77" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1268" type="standard" depart="811.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1269" type="standard" depart="812.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1270" type="standard" depart="812.72" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1271" type="standard" depart="813.01" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1272" type="standard" depart="813.21" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1273" type="standard" depart="813.69" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1274" type="standard" depart="814.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1275" type="standard" depart="814.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1276" type="standard" depart="814.44" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1277" type="standard" depart="815.09" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1278" type="standard" depart="815.24" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1279" type="standard" depart="815.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1280" type="standard" depart="815.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1281" type="standard" depart="815.75" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1282" type="standard" depart="817.19" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1283" type="standard" depart="817.56" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1284" type="standard" depart="817.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1285" type="standard" depart="819.51" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1286" type="standard" depart="819.51" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1287" type="standard" depart="819.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1288" type="standard" depart="820.12" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1289" type="standard" depart="820.66" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1290" type="standard" depart="820.68" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1291" type="standard" depart="820.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1292" type="standard" depart="820.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1293" type="standard" depart="820.94" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1294" type="standard" depart="821.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1295" type="standard" depart="823.18" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1296" type="standard" depart="823.85" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1297" type="standard" depart="824.35" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1298" type="standard" depart="824.44" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1299" type="standard" depart="824.45" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1300" type="standard" depart="824.55" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1301" type="standard" depart="825.07" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_1302" type="standard" depart="825.43" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1303" type="standard" depart="827.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1304" type="standard" depart="827.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1305" type="standard" depart="827.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1306" type="standard" depart="827.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1307" type="standard" depart="827.91" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1308" type="standard" depart="828.18" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1309" type="standard" depart="829.94" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1310" type="standard" depart="831.82" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1311" type="standard" depart="831.88" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1312" type="standard" depart="832.01" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1313" type="standard" depart="835.77" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1314" type="standard" depart="835.97" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1315" type="standard" depart="836.34" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1316" type="standard" depart="837.23" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1317" type="standard" depart="837.47" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1318" type="standard" depart="838.58" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1319" type="standard" depart="838.64" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1320" type="standard" depart="838.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1321" type="standard" depart="838.96" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1322" type="standard" depart="839.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1323" type="standard" depart="839.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1324" type="standard" depart="840.20" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1325" type="standard" depart="840.36" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1326" type="standard" depart="842.01" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1327" type="standard" depart="843.11" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1328" type="standard" depart="843.14" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1329" type="standard" depart="843.29" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1330" type="standard" depart="843.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1331" type="standard" depart="844.71" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1332" type="standard" depart="845.72" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1333" type="standard" depart="847.08" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1334" type="standard" depart="847.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1335" type="standard" depart="847.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1336" type="standard" depart="848.17" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1337" type="standard" depart="848.32" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1338" type="standard" depart="849.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1339" type="standard" depart="849.87" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1340" type="standard" depart="849.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1341" type="standard" depart="850.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1342" type="standard" depart="852.47" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1343" type="standard" depart="852.47" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1344" type="standard" depart="852.49" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1345" type="standard" depart="852.59" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1346" type="standard" depart="853.46" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1347" type="standard" depart="853.77" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1348" type="standard" depart="854.31" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1349" type="standard" depart="854.74" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1350" type="standard" depart="855.55" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1351" type="standard" depart="858.04" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1352" type="standard" depart="858.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1353" type="standard" depart="860.72" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1354" type="standard" depart="863.05" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1355" type="standard" depart="863.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1356" type="standard" depart="863.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1357" type="standard" depart="863.31" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1358" type="standard" depart="863.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1359" type="standard" depart="863.74" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1360" type="standard" depart="867.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1361" type="standard" depart="868.75" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1362" type="standard" depart="869.25" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1363" type="standard" depart="869.56" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1364" type="standard" depart="869.85" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1365" type="standard" depart="872.45" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1366" type="standard" depart="872.64" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1367" type="standard" depart="872.76" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1368" type="standard" depart="873.46" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1369" type="standard" depart="874.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1370" type="standard" depart="874.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1371" type="standard" depart="874.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1372" type="standard" depart="874.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1373" type="standard" depart="875.26" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1374" type="standard" depart="878.04" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1375" type="standard" depart="878.39" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1376" type="standard" depart="879.01" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1377" type="standard" depart="879.48" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1378" type="standard" depart="880.03" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1379" type="standard" depart="880.38" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1380" type="standard" depart="881.31" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1381" type="standard" depart="881.81" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1382" type="standard" depart="881.97" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1383" type="standard" depart="882.17" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1384" type="standard" depart="882.17" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1385" type="standard" depart="882.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1386" type="standard" depart="882.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1387" type="standard" depart="883.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1388" type="standard" depart="884.03" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1389" type="standard" depart="884.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1390" type="standard" depart="885.08" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1391" type="standard" depart="885.09" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1392" type="standard" depart="885.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1393" type="standard" depart="885.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1394" type="standard" depart="885.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1395" type="standard" depart="885.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1396" type="standard" depart="885.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1397" type="standard" depart="885.81" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1398" type="standard" depart="888.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1399" type="standard" depart="888.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1400" type="standard" depart="889.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1401" type="standard" depart="890.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1402" type="standard" depart="891.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1403" type="standard" depart="891.68" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1404" type="standard" depart="892.04" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1405" type="standard" depart="892.38" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1406" type="standard" depart="892.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1407" type="standard" depart="892.72" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1408" type="standard" depart="893.18" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1409" type="standard" depart="893.66" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1410" type="standard" depart="893.66" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1411" type="standard" depart="893.92" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1412" type="standard" depart="893.92" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1413" type="standard" depart="894.61" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1414" type="standard" depart="895.41" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1415" type="standard" depart="896.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1416" type="standard" depart="896.21" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1417" type="standard" depart="896.38" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1418" type="standard" depart="896.54" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1419" type="standard" depart="897.58" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1420" type="standard" depart="898.46" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1421" type="standard" depart="898.46" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1422" type="standard" depart="898.46" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1423" type="standard" depart="898.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1424" type="standard" depart="898.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1425" type="standard" depart="899.08" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1426" type="standard" depart="899.26" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1427" type="standard" depart="899.33" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1428" type="standard" depart="899.41" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1429" type="standard" depart="899.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1430" type="standard" depart="899.74" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1431" type="standard" depart="899.95" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1432" type="standard" depart="899.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1433" type="standard" depart="900.00" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1434" type="standard" depart="900.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1435" type="standard" depart="900.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1436" type="standard" depart="900.50" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1437" type="standard" depart="901.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1438" type="standard" depart="901.75" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1439" type="standard" depart="901.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1440" type="standard" depart="901.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1441" type="standard" depart="902.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1442" type="standard" depart="902.43" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1443" type="standard" depart="902.65" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1444" type="standard" depart="905.10" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1445" type="standard" depart="906.22" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1446" type="standard" depart="907.02" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1447" type="standard" depart="908.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1448" type="standard" depart="909.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1449" type="standard" depart="910.57" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1450" type="standard" depart="910.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1451" type="standard" depart="910.77" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1452" type="standard" depart="910.87" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1453" type="standard" depart="911.09" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1454" type="standard" depart="911.31" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1455" type="standard" depart="911.32" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1456" type="standard" depart="913.08" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1457" type="standard" depart="913.15" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1458" type="standard" depart="914.26" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1459" type="standard" depart="914.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1460" type="standard" depart="914.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1461" type="standard" depart="916.17" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1462" type="standard" depart="917.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1463" type="standard" depart="921.15" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1464" type="standard" depart="921.34" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1465" type="standard" depart="922.07" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1466" type="standard" depart="923.36" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1467" type="standard" depart="923.53" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1468" type="standard" depart="925.18" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1469" type="standard" depart="926.66" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1470" type="standard" depart="928.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1471" type="standard" depart="929.07" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1472" type="standard" depart="929.80" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1473" type="standard" depart="931.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1474" type="standard" depart="933.39" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1475" type="standard" depart="938.51" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1476" type="standard" depart="938.81" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1477" type="standard" depart="939.64" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1478" type="standard" depart="939.76" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1479" type="standard" depart="939.94" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1480" type="standard" depart="940.39" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1481" type="standard" depart="940.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1482" type="standard" depart="940.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1483" type="standard" depart="941.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1484" type="standard" depart="941.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1485" type="standard" depart="941.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1486" type="standard" depart="941.55" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1487" type="standard" depart="942.87" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1488" type="standard" depart="944.01" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1489" type="standard" depart="944.22" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1490" type="standard" depart="944.23" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1491" type="standard" depart="944.49" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1492" type="standard" depart="944.69" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1493" type="standard" depart="946.04" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1494" type="standard" depart="946.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1495" type="standard" depart="947.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1496" type="standard" depart="948.11" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1497" type="standard" depart="949.48" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1498" type="standard" depart="950.24" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1499" type="standard" depart="950.25" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1500" type="standard" depart="950.86" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1501" type="standard" depart="951.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1502" type="standard" depart="952.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1503" type="standard" depart="954.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1504" type="standard" depart="954.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1505" type="standard" depart="954.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1506" type="standard" depart="954.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1507" type="standard" depart="955.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1508" type="standard" depart="956.78" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1509" type="standard" depart="958.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1510" type="standard" depart="959.65" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1511" type="standard" depart="961.06" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1512" type="standard" depart="964.44" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1513" type="standard" depart="964.64" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1514" type="standard" depart="965.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1515" type="standard" depart="965.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1516" type="standard" depart="966.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1517" type="standard" depart="966.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1518" type="standard" depart="967.15" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1519" type="standard" depart="968.32" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1520" type="standard" depart="969.41" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1521" type="standard" depart="969.49" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1522" type="standard" depart="971.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1523" type="standard" depart="971.85" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1524" type="standard" depart="971.86" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1525" type="standard" depart="972.46" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1526" type="standard" depart="972.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1527" type="standard" depart="972.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1528" type="standard" depart="972.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1529" type="standard" depart="973.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1530" type="standard" depart="978.30" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1531" type="standard" depart="979.87" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1532" type="standard" depart="980.00" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1533" type="standard" depart="981.62" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1534" type="standard" depart="982.14" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1535" type="standard" depart="984.13" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1536" type="standard" depart="984.36" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1537" type="standard" depart="985.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1538" type="standard" depart="988.16" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1539" type="standard" depart="992.93" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1540" type="standard" depart="993.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1541" type="standard" depart="993.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1542" type="standard" depart="993.99" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1543" type="standard" depart="994.60" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1544" type="standard" depart="994.80" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1545" type="standard" depart="995.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1546" type="standard" depart="995.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1547" type="standard" depart="996.38" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1548" type="standard" depart="997.20" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1549" type="standard" depart="997.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1550" type="standard" depart="998.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1551" type="standard" depart="998.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1552" type="standard" depart="999.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1553" type="standard" depart="999.40" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1554" type="standard" depart="999.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1555" type="standard" depart="1000.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1556" type="standard" depart="1001.29" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1557" type="standard" depart="1002.81" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1558" type="standard" depart="1005.36" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1559" type="standard" depart="1005.45" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1560" type="standard" depart="1005.88" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1561" type="standard" depart="1008.25" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1562" type="standard" depart="1009.32" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1563" type="standard" depart="1010.62" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1564" type="standard" depart="1010.67" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1565" type="standard" depart="1011.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1566" type="standard" depart="1011.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1567" type="standard" depart="1011.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1568" type="standard" depart="1011.46" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1569" type="standard" depart="1012.66" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1570" type="standard" depart="1013.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1571" type="standard" depart="1017.41" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1572" type="standard" depart="1017.41" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1573" type="standard" depart="1018.57" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1574" type="standard" depart="1019.07" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1575" type="standard" depart="1023.11" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1576" type="standard" depart="1023.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1577" type="standard" depart="1024.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1578" type="standard" depart="1025.36" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1579" type="standard" depart="1025.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1580" type="standard" depart="1025.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1581" type="standard" depart="1027.01" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1582" type="standard" depart="1027.14" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1583" type="standard" depart="1027.48" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1584" type="standard" depart="1027.53" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1585" type="standard" depart="1027.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1586" type="standard" depart="1029.12" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1587" type="standard" depart="1029.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1588" type="standard" depart="1029.49" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1589" type="standard" depart="1030.23" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1590" type="standard" depart="1030.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1591" type="standard" depart="1031.39" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1592" type="standard" depart="1031.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1593" type="standard" depart="1031.83" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1594" type="standard" depart="1033.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1595" type="standard" depart="1033.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1596" type="standard" depart="1033.57" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1597" type="standard" depart="1033.57" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1598" type="standard" depart="1034.49" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1599" type="standard" depart="1034.64" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1600" type="standard" depart="1034.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1601" type="standard" depart="1035.29" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1602" type="standard" depart="1035.29" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1603" type="standard" depart="1036.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1604" type="standard" depart="1037.23" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1605" type="standard" depart="1038.37" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1606" type="standard" depart="1041.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1607" type="standard" depart="1041.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1608" type="standard" depart="1043.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1609" type="standard" depart="1043.60" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1610" type="standard" depart="1043.63" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1611" type="standard" depart="1046.42" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1612" type="standard" depart="1049.59" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1613" type="standard" depart="1049.75" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1614" type="standard" depart="1051.32" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1615" type="standard" depart="1054.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1616" type="standard" depart="1058.92" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1617" type="standard" depart="1061.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1618" type="standard" depart="1063.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1619" type="standard" depart="1063.86" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1620" type="standard" depart="1066.32" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1621" type="standard" depart="1066.36" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1622" type="standard" depart="1066.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1623" type="standard" depart="1067.13" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1624" type="standard" depart="1067.42" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1625" type="standard" depart="1067.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1626" type="standard" depart="1067.66" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1627" type="standard" depart="1068.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1628" type="standard" depart="1068.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1629" type="standard" depart="1069.30" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1630" type="standard" depart="1069.61" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1631" type="standard" depart="1070.15" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1632" type="standard" depart="1071.18" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1633" type="standard" depart="1071.19" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1634" type="standard" depart="1071.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1635" type="standard" depart="1072.91" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1636" type="standard" depart="1072.91" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1637" type="standard" depart="1073.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1638" type="standard" depart="1073.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1639" type="standard" depart="1073.67" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1640" type="standard" depart="1073.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1641" type="standard" depart="1074.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1642" type="standard" depart="1074.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1643" type="standard" depart="1075.58" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1644" type="standard" depart="1075.68" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1645" type="standard" depart="1077.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1646" type="standard" depart="1077.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1647" type="standard" depart="1077.75" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1648" type="standard" depart="1078.44" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1649" type="standard" depart="1079.35" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1650" type="standard" depart="1079.74" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1651" type="standard" depart="1080.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1652" type="standard" depart="1080.46" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1653" type="standard" depart="1081.63" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1654" type="standard" depart="1082.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1655" type="standard" depart="1083.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1656" type="standard" depart="1084.13" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1657" type="standard" depart="1084.40" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1658" type="standard" depart="1086.18" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1659" type="standard" depart="1086.24" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1660" type="standard" depart="1086.51" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1661" type="standard" depart="1086.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1662" type="standard" depart="1086.53" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1663" type="standard" depart="1086.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1664" type="standard" depart="1086.60" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1665" type="standard" depart="1086.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1666" type="standard" depart="1086.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1667" type="standard" depart="1086.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1668" type="standard" depart="1086.97" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1669" type="standard" depart="1087.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1670" type="standard" depart="1089.74" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1671" type="standard" depart="1089.95" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1672" type="standard" depart="1094.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1673" type="standard" depart="1095.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1674" type="standard" depart="1098.16" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1675" type="standard" depart="1098.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1676" type="standard" depart="1100.12" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1677" type="standard" depart="1101.56" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1678" type="standard" depart="1101.70" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1679" type="standard" depart="1101.82" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1680" type="standard" depart="1102.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1681" type="standard" depart="1102.66" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1682" type="standard" depart="1103.42" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1683" type="standard" depart="1104.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1684" type="standard" depart="1107.74" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1685" type="standard" depart="1109.91" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1686" type="standard" depart="1110.21" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1687" type="standard" depart="1111.67" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1688" type="standard" depart="1111.95" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1689" type="standard" depart="1113.78" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1690" type="standard" depart="1114.21" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1691" type="standard" depart="1114.30" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1692" type="standard" depart="1115.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1693" type="standard" depart="1115.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1694" type="standard" depart="1115.47" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1695" type="standard" depart="1115.56" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1696" type="standard" depart="1115.84" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1697" type="standard" depart="1115.97" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1698" type="standard" depart="1119.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1699" type="standard" depart="1121.81" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1700" type="standard" depart="1122.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1701" type="standard" depart="1125.11" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1702" type="standard" depart="1125.31" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1703" type="standard" depart="1125.82" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1704" type="standard" depart="1136.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1705" type="standard" depart="1136.95" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1706" type="standard" depart="1136.95" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1707" type="standard" depart="1137.96" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1708" type="standard" depart="1138.19" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1709" type="standard" depart="1140.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1710" type="standard" depart="1140.26" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1711" type="standard" depart="1141.54" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1712" type="standard" depart="1143.18" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1713" type="standard" depart="1144.30" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1714" type="standard" depart="1144.79" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1715" type="standard" depart="1145.54" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1716" type="standard" depart="1145.70" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1717" type="standard" depart="1146.48" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1718" type="standard" depart="1146.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1719" type="standard" depart="1146.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1720" type="standard" depart="1146.67" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1721" type="standard" depart="1148.59" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1722" type="standard" depart="1148.87" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1723" type="standard" depart="1151.26" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1724" type="standard" depart="1151.26" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1725" type="standard" depart="1151.37" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1726" type="standard" depart="1151.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1727" type="standard" depart="1152.13" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_1728" type="standard" depart="1153.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1729" type="standard" depart="1153.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1730" type="standard" depart="1153.32" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1731" type="standard" depart="1153.69" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1732" type="standard" depart="1154.64" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1733" type="standard" depart="1154.89" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1734" type="standard" depart="1155.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1735" type="standard" depart="1155.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1736" type="standard" depart="1156.33" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1737" type="standard" depart="1156.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1738" type="standard" depart="1156.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1739" type="standard" depart="1157.97" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1740" type="standard" depart="1160.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1741" type="standard" depart="1162.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1742" type="standard" depart="1162.78" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1743" type="standard" depart="1166.16" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1744" type="standard" depart="1166.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1745" type="standard" depart="1167.26" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1746" type="standard" depart="1168.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1747" type="standard" depart="1169.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1748" type="standard" depart="1169.63" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1749" type="standard" depart="1169.71" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1750" type="standard" depart="1169.75" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1751" type="standard" depart="1170.52" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1752" type="standard" depart="1171.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1753" type="standard" depart="1171.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1754" type="standard" depart="1171.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1755" type="standard" depart="1172.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1756" type="standard" depart="1172.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1757" type="standard" depart="1172.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1758" type="standard" depart="1172.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1759" type="standard" depart="1173.57" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1760" type="standard" depart="1173.88" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1761" type="standard" depart="1175.05" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1762" type="standard" depart="1175.36" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1763" type="standard" depart="1175.37" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1764" type="standard" depart="1175.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1765" type="standard" depart="1175.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1766" type="standard" depart="1175.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1767" type="standard" depart="1175.71" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1768" type="standard" depart="1175.86" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1769" type="standard" depart="1177.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1770" type="standard" depart="1177.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1771" type="standard" depart="1177.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1772" type="standard" depart="1178.92" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1773" type="standard" depart="1178.93" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1774" type="standard" depart="1179.74" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1775" type="standard" depart="1180.07" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1776" type="standard" depart="1180.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1777" type="standard" depart="1182.72" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1778" type="standard" depart="1185.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1779" type="standard" depart="1186.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1780" type="standard" depart="1188.00" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_1781" type="standard" depart="1188.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1782" type="standard" depart="1188.75" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1783" type="standard" depart="1189.35" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1784" type="standard" depart="1190.22" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1785" type="standard" depart="1190.23" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1786" type="standard" depart="1191.11" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1787" type="standard" depart="1192.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1788" type="standard" depart="1193.15" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1789" type="standard" depart="1194.16" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1790" type="standard" depart="1195.33" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1791" type="standard" depart="1196.76" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1792" type="standard" depart="1198.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1793" type="standard" depart="1198.93" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1794" type="standard" depart="1199.12" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1795" type="standard" depart="1199.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1796" type="standard" depart="1199.96" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1797" type="standard" depart="1200.02" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1798" type="standard" depart="1200.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1799" type="standard" depart="1200.06" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1800" type="standard" depart="1200.07" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1801" type="standard" depart="1200.10" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1802" type="standard" depart="1200.21" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1803" type="standard" depart="1200.39" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1804" type="standard" depart="1200.91" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1805" type="standard" depart="1201.96" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1806" type="standard" depart="1201.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1807" type="standard" depart="1203.04" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1808" type="standard" depart="1204.09" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1809" type="standard" depart="1204.33" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1810" type="standard" depart="1204.33" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1811" type="standard" depart="1204.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1812" type="standard" depart="1205.24" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1813" type="standard" depart="1205.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1814" type="standard" depart="1206.05" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1815" type="standard" depart="1206.14" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1816" type="standard" depart="1206.14" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1817" type="standard" depart="1207.22" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1818" type="standard" depart="1208.89" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1819" type="standard" depart="1208.93" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1820" type="standard" depart="1209.52" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1821" type="standard" depart="1209.56" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1822" type="standard" depart="1209.62" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1823" type="standard" depart="1209.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1824" type="standard" depart="1210.68" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_1825" type="standard" depart="1211.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1826" type="standard" depart="1212.41" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_1827" type="standard" depart="1212.56" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1828" type="standard" depart="1221.10" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1829" type="standard" depart="1223.34" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1830" type="standard" depart="1223.36" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1831" type="standard" depart="1223.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1832" type="standard" depart="1223.73" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1833" type="standard" depart="1223.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1834" type="standard" depart="1223.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1835" type="standard" depart="1223.96" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1836" type="standard" depart="1224.20" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1837" type="standard" depart="1224.20" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1838" type="standard" depart="1224.45" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1839" type="standard" depart="1227.24" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1840" type="standard" depart="1227.87" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1841" type="standard" depart="1229.34" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1842" type="standard" depart="1230.04" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1843" type="standard" depart="1230.16" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1844" type="standard" depart="1230.57" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1845" type="standard" depart="1230.83" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1846" type="standard" depart="1232.39" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1847" type="standard" depart="1232.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1848" type="standard" depart="1233.97" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1849" type="standard" depart="1234.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1850" type="standard" depart="1237.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1851" type="standard" depart="1238.01" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1852" type="standard" depart="1238.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1853" type="standard" depart="1240.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1854" type="standard" depart="1240.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1855" type="standard" depart="1240.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1856" type="standard" depart="1240.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1857" type="standard" depart="1241.38" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1858" type="standard" depart="1241.51" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1859" type="standard" depart="1242.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1860" type="standard" depart="1242.90" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1861" type="standard" depart="1243.75" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1862" type="standard" depart="1243.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1863" type="standard" depart="1244.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1864" type="standard" depart="1247.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1865" type="standard" depart="1247.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1866" type="standard" depart="1248.98" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1867" type="standard" depart="1249.01" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1868" type="standard" depart="1249.07" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_1869" type="standard" depart="1249.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1870" type="standard" depart="1249.65" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1871" type="standard" depart="1249.81" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1872" type="standard" depart="1254.05" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1873" type="standard" depart="1255.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1874" type="standard" depart="1255.89" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1875" type="standard" depart="1256.32" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1876" type="standard" depart="1256.33" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1877" type="standard" depart="1256.50" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1878" type="standard" depart="1257.77" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1879" type="standard" depart="1260.21" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1880" type="standard" depart="1260.22" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1881" type="standard" depart="1261.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1882" type="standard" depart="1261.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1883" type="standard" depart="1262.14" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1884" type="standard" depart="1262.44" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1885" type="standard" depart="1264.15" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1886" type="standard" depart="1265.14" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1887" type="standard" depart="1265.17" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1888" type="standard" depart="1265.49" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1889" type="standard" depart="1265.71" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1890" type="standard" depart="1265.72" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1891" type="standard" depart="1265.92" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1892" type="standard" depart="1266.59" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1893" type="standard" depart="1266.84" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1894" type="standard" depart="1266.98" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1895" type="standard" depart="1267.72" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1896" type="standard" depart="1267.95" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1897" type="standard" depart="1268.22" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1898" type="standard" depart="1268.32" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1899" type="standard" depart="1269.11" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1900" type="standard" depart="1269.41" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1901" type="standard" depart="1269.63" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1902" type="standard" depart="1269.88" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1903" type="standard" depart="1269.89" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1904" type="standard" depart="1270.75" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1905" type="standard" depart="1271.48" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1906" type="standard" depart="1271.78" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1907" type="standard" depart="1272.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1908" type="standard" depart="1272.56" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1909" type="standard" depart="1272.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1910" type="standard" depart="1272.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1911" type="standard" depart="1273.04" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1912" type="standard" depart="1273.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1913" type="standard" depart="1273.58" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1914" type="standard" depart="1274.16" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1915" type="standard" depart="1274.24" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1916" type="standard" depart="1274.84" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_1917" type="standard" depart="1275.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1918" type="standard" depart="1275.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1919" type="standard" depart="1275.37" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1920" type="standard" depart="1275.80" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1921" type="standard" depart="1276.24" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1922" type="standard" depart="1276.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1923" type="standard" depart="1277.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1924" type="standard" depart="1277.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1925" type="standard" depart="1278.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1926" type="standard" depart="1278.45" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1927" type="standard" depart="1279.21" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1928" type="standard" depart="1281.73" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1929" type="standard" depart="1282.22" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1930" type="standard" depart="1282.86" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1931" type="standard" depart="1282.96" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1932" type="standard" depart="1283.41" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1933" type="standard" depart="1284.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1934" type="standard" depart="1284.63" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1935" type="standard" depart="1287.42" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1936" type="standard" depart="1287.62" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1937" type="standard" depart="1287.82" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1938" type="standard" depart="1290.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1939" type="standard" depart="1291.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1940" type="standard" depart="1291.73" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1941" type="standard" depart="1292.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1942" type="standard" depart="1294.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1943" type="standard" depart="1294.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1944" type="standard" depart="1294.78" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1945" type="standard" depart="1295.70" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1946" type="standard" depart="1296.66" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1947" type="standard" depart="1298.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1948" type="standard" depart="1298.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1949" type="standard" depart="1299.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1950" type="standard" depart="1299.84" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1951" type="standard" depart="1300.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1952" type="standard" depart="1300.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1953" type="standard" depart="1300.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1954" type="standard" depart="1302.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_1955" type="standard" depart="1303.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1956" type="standard" depart="1303.49" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_1957" type="standard" depart="1304.58" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1958" type="standard" depart="1305.27" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1959" type="standard" depart="1305.44" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1960" type="standard" depart="1305.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1961" type="standard" depart="1307.40" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1962" type="standard" depart="1307.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1963" type="standard" depart="1308.36" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_1964" type="standard" depart="1308.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1965" type="standard" depart="1309.20" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1966" type="standard" depart="1309.51" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1967" type="standard" depart="1309.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1968" type="standard" depart="1309.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_1969" type="standard" depart="1309.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_1970" type="standard" depart="1310.07" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1971" type="standard" depart="1310.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_1972" type="standard" depart="1310.12" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1973" type="standard" depart="1310.16" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1974" type="standard" depart="1310.16" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1975" type="standard" depart="1310.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1976" type="standard" depart="1311.21" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1977" type="standard" depart="1311.27" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1978" type="standard" depart="1312.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1979" type="standard" depart="1312.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1980" type="standard" depart="1312.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1981" type="standard" depart="1313.44" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1982" type="standard" depart="1313.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1983" type="standard" depart="1313.77" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1984" type="standard" depart="1313.81" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1985" type="standard" depart="1313.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_1986" type="standard" depart="1314.13" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1987" type="standard" depart="1314.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1988" type="standard" depart="1314.45" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1989" type="standard" depart="1314.96" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1990" type="standard" depart="1314.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_1991" type="standard" depart="1316.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1992" type="standard" depart="1316.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1993" type="standard" depart="1316.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_1994" type="standard" depart="1316.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_1995" type="standard" depart="1316.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_1996" type="standard" depart="1316.57" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1997" type="standard" depart="1317.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1998" type="standard" depart="1318.05" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_1999" type="standard" depart="1318.05" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2000" type="standard" depart="1319.17" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2001" type="standard" depart="1320.39" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2002" type="standard" depart="1323.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2003" type="standard" depart="1324.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2004" type="standard" depart="1324.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2005" type="standard" depart="1325.33" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2006" type="standard" depart="1328.70" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2007" type="standard" depart="1328.74" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2008" type="standard" depart="1329.83" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2009" type="standard" depart="1330.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2010" type="standard" depart="1330.01" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2011" type="standard" depart="1332.67" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2012" type="standard" depart="1332.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2013" type="standard" depart="1333.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2014" type="standard" depart="1333.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2015" type="standard" depart="1333.37" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2016" type="standard" depart="1333.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2017" type="standard" depart="1334.38" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2018" type="standard" depart="1335.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2019" type="standard" depart="1335.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2020" type="standard" depart="1337.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2021" type="standard" depart="1338.13" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2022" type="standard" depart="1338.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2023" type="standard" depart="1341.31" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2024" type="standard" depart="1341.46" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2025" type="standard" depart="1341.60" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2026" type="standard" depart="1341.73" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2027" type="standard" depart="1345.00" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2028" type="standard" depart="1346.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2029" type="standard" depart="1346.41" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2030" type="standard" depart="1346.91" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2031" type="standard" depart="1348.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2032" type="standard" depart="1348.23" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2033" type="standard" depart="1348.48" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2034" type="standard" depart="1348.50" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2035" type="standard" depart="1349.29" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2036" type="standard" depart="1349.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2037" type="standard" depart="1350.90" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2038" type="standard" depart="1351.93" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2039" type="standard" depart="1351.93" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2040" type="standard" depart="1353.25" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2041" type="standard" depart="1353.67" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2042" type="standard" depart="1356.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2043" type="standard" depart="1356.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2044" type="standard" depart="1357.24" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2045" type="standard" depart="1357.45" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2046" type="standard" depart="1357.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2047" type="standard" depart="1357.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2048" type="standard" depart="1357.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2049" type="standard" depart="1358.20" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2050" type="standard" depart="1358.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2051" type="standard" depart="1360.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2052" type="standard" depart="1360.69" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2053" type="standard" depart="1360.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2054" type="standard" depart="1360.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2055" type="standard" depart="1361.18" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2056" type="standard" depart="1361.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2057" type="standard" depart="1362.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2058" type="standard" depart="1362.34" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2059" type="standard" depart="1362.72" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2060" type="standard" depart="1362.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2061" type="standard" depart="1363.13" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2062" type="standard" depart="1363.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2063" type="standard" depart="1364.09" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2064" type="standard" depart="1364.34" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2065" type="standard" depart="1364.87" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2066" type="standard" depart="1364.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2067" type="standard" depart="1365.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2068" type="standard" depart="1365.52" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2069" type="standard" depart="1367.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2070" type="standard" depart="1368.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2071" type="standard" depart="1369.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2072" type="standard" depart="1369.55" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2073" type="standard" depart="1369.75" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2074" type="standard" depart="1370.85" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2075" type="standard" depart="1371.14" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2076" type="standard" depart="1373.83" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2077" type="standard" depart="1376.68" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2078" type="standard" depart="1377.64" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2079" type="standard" depart="1378.08" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2080" type="standard" depart="1378.30" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2081" type="standard" depart="1379.35" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2082" type="standard" depart="1381.31" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2083" type="standard" depart="1382.60" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2084" type="standard" depart="1382.65" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2085" type="standard" depart="1386.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2086" type="standard" depart="1386.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2087" type="standard" depart="1387.19" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2088" type="standard" depart="1387.85" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2089" type="standard" depart="1387.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2090" type="standard" depart="1387.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2091" type="standard" depart="1387.99" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2092" type="standard" depart="1387.99" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2093" type="standard" depart="1388.02" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2094" type="standard" depart="1388.04" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2095" type="standard" depart="1389.29" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_2096" type="standard" depart="1389.33" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2097" type="standard" depart="1390.98" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2098" type="standard" depart="1391.52" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2099" type="standard" depart="1392.79" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2100" type="standard" depart="1393.02" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2101" type="standard" depart="1393.09" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2102" type="standard" depart="1393.09" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2103" type="standard" depart="1393.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2104" type="standard" depart="1393.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2105" type="standard" depart="1394.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2106" type="standard" depart="1394.75" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2107" type="standard" depart="1395.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2108" type="standard" depart="1397.16" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2109" type="standard" depart="1398.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2110" type="standard" depart="1398.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2111" type="standard" depart="1399.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2112" type="standard" depart="1399.90" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2113" type="standard" depart="1400.64" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2114" type="standard" depart="1401.10" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2115" type="standard" depart="1403.11" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2116" type="standard" depart="1403.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2117" type="standard" depart="1405.53" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2118" type="standard" depart="1409.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2119" type="standard" depart="1409.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2120" type="standard" depart="1409.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2121" type="standard" depart="1412.11" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2122" type="standard" depart="1412.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2123" type="standard" depart="1413.20" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2124" type="standard" depart="1413.23" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2125" type="standard" depart="1413.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2126" type="standard" depart="1414.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2127" type="standard" depart="1414.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2128" type="standard" depart="1414.45" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2129" type="standard" depart="1415.91" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2130" type="standard" depart="1415.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2131" type="standard" depart="1416.56" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2132" type="standard" depart="1417.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2133" type="standard" depart="1417.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2134" type="standard" depart="1417.37" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2135" type="standard" depart="1417.84" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2136" type="standard" depart="1418.04" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2137" type="standard" depart="1418.57" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2138" type="standard" depart="1418.58" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2139" type="standard" depart="1419.18" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2140" type="standard" depart="1419.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2141" type="standard" depart="1419.61" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2142" type="standard" depart="1419.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2143" type="standard" depart="1419.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2144" type="standard" depart="1420.64" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2145" type="standard" depart="1421.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2146" type="standard" depart="1421.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2147" type="standard" depart="1421.34" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2148" type="standard" depart="1421.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2149" type="standard" depart="1422.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2150" type="standard" depart="1423.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2151" type="standard" depart="1423.27" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2152" type="standard" depart="1423.30" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2153" type="standard" depart="1423.70" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2154" type="standard" depart="1423.91" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2155" type="standard" depart="1424.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2156" type="standard" depart="1424.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2157" type="standard" depart="1424.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2158" type="standard" depart="1424.96" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2159" type="standard" depart="1426.56" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2160" type="standard" depart="1427.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2161" type="standard" depart="1427.65" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2162" type="standard" depart="1427.84" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2163" type="standard" depart="1431.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2164" type="standard" depart="1431.59" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2165" type="standard" depart="1431.98" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2166" type="standard" depart="1434.56" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2167" type="standard" depart="1434.66" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2168" type="standard" depart="1435.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2169" type="standard" depart="1436.74" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2170" type="standard" depart="1437.51" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2171" type="standard" depart="1438.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2172" type="standard" depart="1441.29" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2173" type="standard" depart="1441.35" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2174" type="standard" depart="1441.77" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2175" type="standard" depart="1443.69" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2176" type="standard" depart="1443.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2177" type="standard" depart="1445.11" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2178" type="standard" depart="1446.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2179" type="standard" depart="1446.94" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2180" type="standard" depart="1447.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2181" type="standard" depart="1447.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2182" type="standard" depart="1447.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2183" type="standard" depart="1447.60" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2184" type="standard" depart="1447.69" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2185" type="standard" depart="1447.69" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2186" type="standard" depart="1447.71" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2187" type="standard" depart="1447.76" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2188" type="standard" depart="1448.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2189" type="standard" depart="1448.84" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2190" type="standard" depart="1449.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2191" type="standard" depart="1449.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2192" type="standard" depart="1450.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2193" type="standard" depart="1450.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2194" type="standard" depart="1450.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2195" type="standard" depart="1452.04" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2196" type="standard" depart="1452.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2197" type="standard" depart="1453.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2198" type="standard" depart="1453.34" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2199" type="standard" depart="1453.40" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2200" type="standard" depart="1453.41" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2201" type="standard" depart="1453.42" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2202" type="standard" depart="1453.44" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2203" type="standard" depart="1454.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2204" type="standard" depart="1454.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2205" type="standard" depart="1454.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2206" type="standard" depart="1454.73" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2207" type="standard" depart="1455.52" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2208" type="standard" depart="1455.54" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2209" type="standard" depart="1455.71" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2210" type="standard" depart="1455.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2211" type="standard" depart="1456.14" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2212" type="standard" depart="1456.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2213" type="standard" depart="1459.24" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2214" type="standard" depart="1459.44" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2215" type="standard" depart="1461.47" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2216" type="standard" depart="1461.72" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2217" type="standard" depart="1462.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2218" type="standard" depart="1462.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2219" type="standard" depart="1462.14" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2220" type="standard" depart="1462.17" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2221" type="standard" depart="1462.61" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2222" type="standard" depart="1463.91" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2223" type="standard" depart="1464.04" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2224" type="standard" depart="1464.05" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2225" type="standard" depart="1464.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2226" type="standard" depart="1464.13" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2227" type="standard" depart="1464.24" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2228" type="standard" depart="1464.74" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2229" type="standard" depart="1464.97" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2230" type="standard" depart="1465.46" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2231" type="standard" depart="1465.98" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2232" type="standard" depart="1465.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2233" type="standard" depart="1465.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2234" type="standard" depart="1466.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2235" type="standard" depart="1466.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2236" type="standard" depart="1467.74" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2237" type="standard" depart="1468.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2238" type="standard" depart="1468.33" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2239" type="standard" depart="1468.75" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2240" type="standard" depart="1468.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2241" type="standard" depart="1468.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2242" type="standard" depart="1469.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2243" type="standard" depart="1469.54" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2244" type="standard" depart="1471.63" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2245" type="standard" depart="1472.64" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2246" type="standard" depart="1472.64" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2247" type="standard" depart="1472.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2248" type="standard" depart="1472.73" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2249" type="standard" depart="1472.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2250" type="standard" depart="1476.06" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2251" type="standard" depart="1476.42" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2252" type="standard" depart="1476.52" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2253" type="standard" depart="1478.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2254" type="standard" depart="1479.42" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2255" type="standard" depart="1480.33" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2256" type="standard" depart="1480.34" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2257" type="standard" depart="1481.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2258" type="standard" depart="1481.74" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2259" type="standard" depart="1484.59" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2260" type="standard" depart="1486.21" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2261" type="standard" depart="1489.63" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2262" type="standard" depart="1491.51" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2263" type="standard" depart="1491.89" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2264" type="standard" depart="1492.00" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2265" type="standard" depart="1492.66" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2266" type="standard" depart="1492.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2267" type="standard" depart="1492.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2268" type="standard" depart="1493.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2269" type="standard" depart="1494.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2270" type="standard" depart="1495.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2271" type="standard" depart="1496.07" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2272" type="standard" depart="1496.53" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2273" type="standard" depart="1496.78" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2274" type="standard" depart="1497.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2275" type="standard" depart="1497.85" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2276" type="standard" depart="1498.18" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2277" type="standard" depart="1498.21" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2278" type="standard" depart="1498.62" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2279" type="standard" depart="1499.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2280" type="standard" depart="1499.14" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2281" type="standard" depart="1499.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2282" type="standard" depart="1499.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2283" type="standard" depart="1500.01" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2284" type="standard" depart="1500.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2285" type="standard" depart="1500.09" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2286" type="standard" depart="1500.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2287" type="standard" depart="1500.16" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2288" type="standard" depart="1500.23" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2289" type="standard" depart="1500.26" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2290" type="standard" depart="1500.35" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2291" type="standard" depart="1500.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2292" type="standard" depart="1500.58" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2293" type="standard" depart="1500.62" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_2294" type="standard" depart="1500.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2295" type="standard" depart="1501.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2296" type="standard" depart="1501.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2297" type="standard" depart="1501.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2298" type="standard" depart="1501.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2299" type="standard" depart="1502.26" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2300" type="standard" depart="1502.43" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2301" type="standard" depart="1502.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2302" type="standard" depart="1506.17" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2303" type="standard" depart="1506.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2304" type="standard" depart="1507.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2305" type="standard" depart="1507.92" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2306" type="standard" depart="1508.03" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2307" type="standard" depart="1508.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2308" type="standard" depart="1508.60" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2309" type="standard" depart="1508.90" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2310" type="standard" depart="1510.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2311" type="standard" depart="1511.29" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2312" type="standard" depart="1511.29" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2313" type="standard" depart="1511.56" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2314" type="standard" depart="1512.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2315" type="standard" depart="1512.75" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2316" type="standard" depart="1513.71" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2317" type="standard" depart="1514.48" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2318" type="standard" depart="1514.51" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2319" type="standard" depart="1514.66" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2320" type="standard" depart="1515.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2321" type="standard" depart="1515.25" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2322" type="standard" depart="1516.66" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2323" type="standard" depart="1517.40" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2324" type="standard" depart="1517.76" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2325" type="standard" depart="1518.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2326" type="standard" depart="1518.51" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2327" type="standard" depart="1518.59" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_2328" type="standard" depart="1518.79" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2329" type="standard" depart="1518.84" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2330" type="standard" depart="1518.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2331" type="standard" depart="1520.11" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2332" type="standard" depart="1520.14" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2333" type="standard" depart="1520.33" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2334" type="standard" depart="1520.34" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2335" type="standard" depart="1520.34" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2336" type="standard" depart="1520.35" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2337" type="standard" depart="1520.78" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2338" type="standard" depart="1520.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2339" type="standard" depart="1521.00" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2340" type="standard" depart="1521.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2341" type="standard" depart="1521.18" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2342" type="standard" depart="1521.21" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2343" type="standard" depart="1521.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2344" type="standard" depart="1521.75" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2345" type="standard" depart="1521.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2346" type="standard" depart="1522.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2347" type="standard" depart="1523.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2348" type="standard" depart="1524.04" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2349" type="standard" depart="1524.94" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2350" type="standard" depart="1525.26" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2351" type="standard" depart="1525.28" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_2352" type="standard" depart="1525.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2353" type="standard" depart="1526.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2354" type="standard" depart="1527.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2355" type="standard" depart="1528.35" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2356" type="standard" depart="1530.95" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2357" type="standard" depart="1531.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2358" type="standard" depart="1531.65" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2359" type="standard" depart="1531.85" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2360" type="standard" depart="1532.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2361" type="standard" depart="1535.26" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2362" type="standard" depart="1536.17" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2363" type="standard" depart="1536.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2364" type="standard" depart="1539.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2365" type="standard" depart="1539.29" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2366" type="standard" depart="1539.30" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2367" type="standard" depart="1542.48" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2368" type="standard" depart="1543.79" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2369" type="standard" depart="1543.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2370" type="standard" depart="1544.15" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2371" type="standard" depart="1545.88" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2372" type="standard" depart="1547.08" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2373" type="standard" depart="1547.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2374" type="standard" depart="1548.03" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2375" type="standard" depart="1548.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2376" type="standard" depart="1550.57" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2377" type="standard" depart="1551.21" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2378" type="standard" depart="1553.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2379" type="standard" depart="1555.71" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2380" type="standard" depart="1556.75" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2381" type="standard" depart="1556.75" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2382" type="standard" depart="1557.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2383" type="standard" depart="1557.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2384" type="standard" depart="1557.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2385" type="standard" depart="1557.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2386" type="standard" depart="1557.53" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2387" type="standard" depart="1557.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2388" type="standard" depart="1557.84" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2389" type="standard" depart="1558.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2390" type="standard" depart="1559.45" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2391" type="standard" depart="1559.86" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2392" type="standard" depart="1559.86" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2393" type="standard" depart="1561.15" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2394" type="standard" depart="1561.20" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2395" type="standard" depart="1561.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2396" type="standard" depart="1561.60" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2397" type="standard" depart="1562.30" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2398" type="standard" depart="1562.68" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2399" type="standard" depart="1563.11" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2400" type="standard" depart="1563.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2401" type="standard" depart="1565.10" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2402" type="standard" depart="1565.11" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2403" type="standard" depart="1565.19" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2404" type="standard" depart="1565.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2405" type="standard" depart="1566.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2406" type="standard" depart="1566.28" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2407" type="standard" depart="1566.67" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2408" type="standard" depart="1566.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2409" type="standard" depart="1568.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2410" type="standard" depart="1569.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2411" type="standard" depart="1569.66" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2412" type="standard" depart="1569.68" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2413" type="standard" depart="1569.73" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2414" type="standard" depart="1569.75" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2415" type="standard" depart="1569.84" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2416" type="standard" depart="1569.84" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2417" type="standard" depart="1570.77" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2418" type="standard" depart="1571.17" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2419" type="standard" depart="1572.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2420" type="standard" depart="1572.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2421" type="standard" depart="1572.89" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2422" type="standard" depart="1573.55" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2423" type="standard" depart="1573.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2424" type="standard" depart="1574.33" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2425" type="standard" depart="1575.41" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2426" type="standard" depart="1575.55" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2427" type="standard" depart="1575.74" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2428" type="standard" depart="1576.20" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2429" type="standard" depart="1576.47" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2430" type="standard" depart="1576.97" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2431" type="standard" depart="1577.22" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2432" type="standard" depart="1577.43" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2433" type="standard" depart="1578.27" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2434" type="standard" depart="1578.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2435" type="standard" depart="1581.17" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2436" type="standard" depart="1581.78" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2437" type="standard" depart="1582.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2438" type="standard" depart="1582.28" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2439" type="standard" depart="1582.47" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2440" type="standard" depart="1582.72" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2441" type="standard" depart="1584.04" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2442" type="standard" depart="1584.68" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2443" type="standard" depart="1584.90" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2444" type="standard" depart="1586.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2445" type="standard" depart="1590.11" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2446" type="standard" depart="1590.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2447" type="standard" depart="1592.06" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2448" type="standard" depart="1592.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2449" type="standard" depart="1593.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2450" type="standard" depart="1594.34" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2451" type="standard" depart="1595.40" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2452" type="standard" depart="1595.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2453" type="standard" depart="1595.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2454" type="standard" depart="1595.70" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2455" type="standard" depart="1597.04" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2456" type="standard" depart="1597.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2457" type="standard" depart="1597.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2458" type="standard" depart="1599.06" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2459" type="standard" depart="1599.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2460" type="standard" depart="1599.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2461" type="standard" depart="1599.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2462" type="standard" depart="1602.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2463" type="standard" depart="1603.72" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2464" type="standard" depart="1605.19" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2465" type="standard" depart="1606.45" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2466" type="standard" depart="1606.60" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2467" type="standard" depart="1606.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2468" type="standard" depart="1608.31" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2469" type="standard" depart="1609.09" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2470" type="standard" depart="1610.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2471" type="standard" depart="1610.08" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2472" type="standard" depart="1612.06" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2473" type="standard" depart="1615.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2474" type="standard" depart="1615.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2475" type="standard" depart="1615.50" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2476" type="standard" depart="1616.22" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2477" type="standard" depart="1617.94" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2478" type="standard" depart="1618.14" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2479" type="standard" depart="1618.16" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2480" type="standard" depart="1618.89" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2481" type="standard" depart="1619.07" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2482" type="standard" depart="1619.15" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2483" type="standard" depart="1619.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2484" type="standard" depart="1620.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2485" type="standard" depart="1620.72" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2486" type="standard" depart="1621.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2487" type="standard" depart="1621.53" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2488" type="standard" depart="1622.22" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2489" type="standard" depart="1623.01" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2490" type="standard" depart="1623.07" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2491" type="standard" depart="1623.08" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2492" type="standard" depart="1623.09" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2493" type="standard" depart="1623.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2494" type="standard" depart="1624.56" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2495" type="standard" depart="1625.16" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2496" type="standard" depart="1625.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2497" type="standard" depart="1625.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2498" type="standard" depart="1625.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2499" type="standard" depart="1625.30" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2500" type="standard" depart="1625.96" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2501" type="standard" depart="1626.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2502" type="standard" depart="1626.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2503" type="standard" depart="1626.28" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2504" type="standard" depart="1626.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2505" type="standard" depart="1627.74" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2506" type="standard" depart="1627.95" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2507" type="standard" depart="1628.81" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2508" type="standard" depart="1628.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2509" type="standard" depart="1631.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2510" type="standard" depart="1632.00" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2511" type="standard" depart="1632.61" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2512" type="standard" depart="1635.10" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2513" type="standard" depart="1635.39" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2514" type="standard" depart="1635.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2515" type="standard" depart="1635.80" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2516" type="standard" depart="1635.82" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2517" type="standard" depart="1637.18" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2518" type="standard" depart="1641.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2519" type="standard" depart="1644.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2520" type="standard" depart="1644.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2521" type="standard" depart="1648.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2522" type="standard" depart="1648.03" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2523" type="standard" depart="1648.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2524" type="standard" depart="1649.18" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2525" type="standard" depart="1649.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2526" type="standard" depart="1649.39" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2527" type="standard" depart="1649.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2528" type="standard" depart="1650.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2529" type="standard" depart="1651.86" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2530" type="standard" depart="1651.88" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2531" type="standard" depart="1653.25" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2532" type="standard" depart="1653.48" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2533" type="standard" depart="1655.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2534" type="standard" depart="1655.81" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2535" type="standard" depart="1656.06" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2536" type="standard" depart="1656.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2537" type="standard" depart="1656.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2538" type="standard" depart="1656.70" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2539" type="standard" depart="1657.24" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2540" type="standard" depart="1657.25" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2541" type="standard" depart="1659.10" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2542" type="standard" depart="1660.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2543" type="standard" depart="1660.81" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2544" type="standard" depart="1661.77" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2545" type="standard" depart="1662.63" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2546" type="standard" depart="1662.99" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2547" type="standard" depart="1663.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2548" type="standard" depart="1663.38" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2549" type="standard" depart="1663.46" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2550" type="standard" depart="1663.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2551" type="standard" depart="1664.71" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2552" type="standard" depart="1666.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2553" type="standard" depart="1666.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2554" type="standard" depart="1666.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2555" type="standard" depart="1666.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2556" type="standard" depart="1668.75" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2557" type="standard" depart="1669.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2558" type="standard" depart="1669.80" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2559" type="standard" depart="1670.08" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2560" type="standard" depart="1670.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2561" type="standard" depart="1671.67" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2562" type="standard" depart="1671.69" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2563" type="standard" depart="1671.71" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2564" type="standard" depart="1672.36" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2565" type="standard" depart="1672.54" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2566" type="standard" depart="1673.69" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2567" type="standard" depart="1673.89" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2568" type="standard" depart="1674.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2569" type="standard" depart="1675.29" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2570" type="standard" depart="1675.73" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2571" type="standard" depart="1675.76" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2572" type="standard" depart="1675.97" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2573" type="standard" depart="1676.10" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2574" type="standard" depart="1676.67" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2575" type="standard" depart="1676.68" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2576" type="standard" depart="1676.69" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2577" type="standard" depart="1676.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2578" type="standard" depart="1677.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2579" type="standard" depart="1677.53" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2580" type="standard" depart="1677.62" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_2581" type="standard" depart="1677.62" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2582" type="standard" depart="1677.94" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2583" type="standard" depart="1677.94" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2584" type="standard" depart="1677.96" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2585" type="standard" depart="1678.75" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2586" type="standard" depart="1679.18" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2587" type="standard" depart="1679.21" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2588" type="standard" depart="1679.33" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2589" type="standard" depart="1679.36" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2590" type="standard" depart="1679.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2591" type="standard" depart="1682.09" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2592" type="standard" depart="1682.17" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2593" type="standard" depart="1682.61" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2594" type="standard" depart="1683.40" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2595" type="standard" depart="1683.57" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2596" type="standard" depart="1683.88" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2597" type="standard" depart="1686.57" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2598" type="standard" depart="1686.61" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_2599" type="standard" depart="1687.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2600" type="standard" depart="1687.74" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2601" type="standard" depart="1688.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2602" type="standard" depart="1688.28" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2603" type="standard" depart="1688.29" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2604" type="standard" depart="1690.42" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2605" type="standard" depart="1690.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2606" type="standard" depart="1690.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2607" type="standard" depart="1691.74" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2608" type="standard" depart="1691.76" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2609" type="standard" depart="1691.76" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2610" type="standard" depart="1692.23" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2611" type="standard" depart="1693.32" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2612" type="standard" depart="1693.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2613" type="standard" depart="1695.90" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2614" type="standard" depart="1696.39" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2615" type="standard" depart="1697.15" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_2616" type="standard" depart="1698.12" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2617" type="standard" depart="1698.13" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_2618" type="standard" depart="1698.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2619" type="standard" depart="1699.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2620" type="standard" depart="1699.63" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2621" type="standard" depart="1702.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2622" type="standard" depart="1703.94" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2623" type="standard" depart="1704.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2624" type="standard" depart="1705.36" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2625" type="standard" depart="1705.37" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2626" type="standard" depart="1706.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2627" type="standard" depart="1706.89" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2628" type="standard" depart="1707.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2629" type="standard" depart="1707.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2630" type="standard" depart="1707.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2631" type="standard" depart="1707.43" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2632" type="standard" depart="1710.43" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2633" type="standard" depart="1711.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2634" type="standard" depart="1713.78" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2635" type="standard" depart="1714.10" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2636" type="standard" depart="1714.27" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2637" type="standard" depart="1714.39" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2638" type="standard" depart="1714.53" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2639" type="standard" depart="1714.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2640" type="standard" depart="1715.35" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2641" type="standard" depart="1717.56" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2642" type="standard" depart="1717.59" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2643" type="standard" depart="1718.50" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2644" type="standard" depart="1718.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2645" type="standard" depart="1718.88" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2646" type="standard" depart="1719.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2647" type="standard" depart="1721.30" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2648" type="standard" depart="1721.49" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2649" type="standard" depart="1721.80" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2650" type="standard" depart="1721.82" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2651" type="standard" depart="1724.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2652" type="standard" depart="1724.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2653" type="standard" depart="1725.34" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2654" type="standard" depart="1725.35" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2655" type="standard" depart="1725.37" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2656" type="standard" depart="1725.38" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2657" type="standard" depart="1726.65" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2658" type="standard" depart="1726.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2659" type="standard" depart="1729.41" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2660" type="standard" depart="1731.47" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2661" type="standard" depart="1731.60" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2662" type="standard" depart="1731.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2663" type="standard" depart="1734.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2664" type="standard" depart="1734.54" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2665" type="standard" depart="1734.78" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2666" type="standard" depart="1734.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2667" type="standard" depart="1735.31" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2668" type="standard" depart="1736.00" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2669" type="standard" depart="1736.25" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2670" type="standard" depart="1736.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2671" type="standard" depart="1737.01" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2672" type="standard" depart="1738.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2673" type="standard" depart="1738.38" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2674" type="standard" depart="1738.38" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2675" type="standard" depart="1738.68" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2676" type="standard" depart="1738.77" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2677" type="standard" depart="1741.52" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2678" type="standard" depart="1742.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2679" type="standard" depart="1743.31" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2680" type="standard" depart="1743.58" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2681" type="standard" depart="1743.58" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2682" type="standard" depart="1744.23" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2683" type="standard" depart="1744.52" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2684" type="standard" depart="1744.83" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2685" type="standard" depart="1744.84" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2686" type="standard" depart="1744.98" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2687" type="standard" depart="1746.51" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2688" type="standard" depart="1751.43" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2689" type="standard" depart="1751.48" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2690" type="standard" depart="1751.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2691" type="standard" depart="1752.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2692" type="standard" depart="1752.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2693" type="standard" depart="1754.80" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2694" type="standard" depart="1754.81" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2695" type="standard" depart="1757.61" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2696" type="standard" depart="1758.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2697" type="standard" depart="1759.87" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2698" type="standard" depart="1761.71" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2699" type="standard" depart="1762.22" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2700" type="standard" depart="1762.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2701" type="standard" depart="1763.04" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2702" type="standard" depart="1765.86" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2703" type="standard" depart="1766.51" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2704" type="standard" depart="1766.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2705" type="standard" depart="1768.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2706" type="standard" depart="1768.58" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_2707" type="standard" depart="1768.87" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2708" type="standard" depart="1769.63" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2709" type="standard" depart="1770.06" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2710" type="standard" depart="1770.12" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2711" type="standard" depart="1771.30" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2712" type="standard" depart="1771.47" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2713" type="standard" depart="1771.47" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2714" type="standard" depart="1773.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2715" type="standard" depart="1774.66" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2716" type="standard" depart="1774.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2717" type="standard" depart="1775.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2718" type="standard" depart="1777.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2719" type="standard" depart="1777.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2720" type="standard" depart="1779.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2721" type="standard" depart="1779.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2722" type="standard" depart="1779.79" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2723" type="standard" depart="1779.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2724" type="standard" depart="1782.36" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2725" type="standard" depart="1782.36" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2726" type="standard" depart="1782.86" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2727" type="standard" depart="1782.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2728" type="standard" depart="1782.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2729" type="standard" depart="1783.01" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2730" type="standard" depart="1784.10" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2731" type="standard" depart="1784.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2732" type="standard" depart="1786.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2733" type="standard" depart="1786.78" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2734" type="standard" depart="1786.85" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2735" type="standard" depart="1786.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2736" type="standard" depart="1788.39" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2737" type="standard" depart="1788.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2738" type="standard" depart="1788.94" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2739" type="standard" depart="1789.28" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2740" type="standard" depart="1791.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2741" type="standard" depart="1791.81" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2742" type="standard" depart="1793.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2743" type="standard" depart="1793.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2744" type="standard" depart="1795.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2745" type="standard" depart="1795.34" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2746" type="standard" depart="1795.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2747" type="standard" depart="1795.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2748" type="standard" depart="1796.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2749" type="standard" depart="1796.32" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2750" type="standard" depart="1796.80" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2751" type="standard" depart="1797.12" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2752" type="standard" depart="1797.24" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2753" type="standard" depart="1797.40" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2754" type="standard" depart="1797.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2755" type="standard" depart="1798.60" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2756" type="standard" depart="1798.74" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2757" type="standard" depart="1799.41" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2758" type="standard" depart="1799.84" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2759" type="standard" depart="1799.89" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2760" type="standard" depart="1799.94" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2761" type="standard" depart="1800.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2762" type="standard" depart="1800.00" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2763" type="standard" depart="1800.21" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2764" type="standard" depart="1800.36" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2765" type="standard" depart="1800.44" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2766" type="standard" depart="1800.47" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2767" type="standard" depart="1801.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2768" type="standard" depart="1801.77" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2769" type="standard" depart="1803.50" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2770" type="standard" depart="1803.51" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2771" type="standard" depart="1803.52" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2772" type="standard" depart="1803.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2773" type="standard" depart="1804.45" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2774" type="standard" depart="1805.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2775" type="standard" depart="1805.16" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2776" type="standard" depart="1805.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2777" type="standard" depart="1805.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2778" type="standard" depart="1806.00" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2779" type="standard" depart="1806.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2780" type="standard" depart="1806.21" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2781" type="standard" depart="1806.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2782" type="standard" depart="1806.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2783" type="standard" depart="1807.83" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2784" type="standard" depart="1807.86" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2785" type="standard" depart="1807.94" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2786" type="standard" depart="1808.52" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2787" type="standard" depart="1809.57" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2788" type="standard" depart="1809.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2789" type="standard" depart="1809.83" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2790" type="standard" depart="1811.20" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2791" type="standard" depart="1811.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2792" type="standard" depart="1812.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2793" type="standard" depart="1816.41" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2794" type="standard" depart="1816.47" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2795" type="standard" depart="1816.58" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2796" type="standard" depart="1816.85" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2797" type="standard" depart="1818.24" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2798" type="standard" depart="1818.59" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2799" type="standard" depart="1819.87" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2800" type="standard" depart="1822.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2801" type="standard" depart="1823.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2802" type="standard" depart="1825.31" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2803" type="standard" depart="1825.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2804" type="standard" depart="1826.69" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2805" type="standard" depart="1826.75" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2806" type="standard" depart="1827.10" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2807" type="standard" depart="1827.11" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2808" type="standard" depart="1827.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2809" type="standard" depart="1827.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2810" type="standard" depart="1828.16" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2811" type="standard" depart="1829.85" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2812" type="standard" depart="1832.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2813" type="standard" depart="1832.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2814" type="standard" depart="1832.55" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2815" type="standard" depart="1832.76" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2816" type="standard" depart="1833.74" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2817" type="standard" depart="1834.13" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2818" type="standard" depart="1834.21" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2819" type="standard" depart="1835.58" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2820" type="standard" depart="1837.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2821" type="standard" depart="1837.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2822" type="standard" depart="1837.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2823" type="standard" depart="1838.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2824" type="standard" depart="1838.85" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2825" type="standard" depart="1839.24" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2826" type="standard" depart="1839.29" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_2827" type="standard" depart="1841.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2828" type="standard" depart="1844.08" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2829" type="standard" depart="1844.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2830" type="standard" depart="1845.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2831" type="standard" depart="1845.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2832" type="standard" depart="1845.87" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2833" type="standard" depart="1847.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2834" type="standard" depart="1848.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2835" type="standard" depart="1848.78" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2836" type="standard" depart="1848.84" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2837" type="standard" depart="1848.89" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2838" type="standard" depart="1849.04" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2839" type="standard" depart="1849.27" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2840" type="standard" depart="1850.92" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2841" type="standard" depart="1851.79" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2842" type="standard" depart="1852.77" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2843" type="standard" depart="1854.62" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2844" type="standard" depart="1854.83" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_2845" type="standard" depart="1856.44" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2846" type="standard" depart="1856.96" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2847" type="standard" depart="1857.02" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2848" type="standard" depart="1857.63" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2849" type="standard" depart="1858.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2850" type="standard" depart="1859.23" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2851" type="standard" depart="1861.20" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2852" type="standard" depart="1861.23" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2853" type="standard" depart="1862.95" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2854" type="standard" depart="1863.66" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2855" type="standard" depart="1864.46" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2856" type="standard" depart="1865.55" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2857" type="standard" depart="1867.46" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2858" type="standard" depart="1868.33" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2859" type="standard" depart="1870.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2860" type="standard" depart="1872.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2861" type="standard" depart="1874.79" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2862" type="standard" depart="1874.79" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2863" type="standard" depart="1875.55" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2864" type="standard" depart="1875.88" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2865" type="standard" depart="1876.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2866" type="standard" depart="1876.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2867" type="standard" depart="1877.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2868" type="standard" depart="1878.24" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2869" type="standard" depart="1878.27" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2870" type="standard" depart="1878.29" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2871" type="standard" depart="1878.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2872" type="standard" depart="1879.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2873" type="standard" depart="1879.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2874" type="standard" depart="1879.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_2875" type="standard" depart="1880.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2876" type="standard" depart="1881.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2877" type="standard" depart="1881.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2878" type="standard" depart="1882.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2879" type="standard" depart="1883.44" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2880" type="standard" depart="1884.22" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2881" type="standard" depart="1884.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2882" type="standard" depart="1885.52" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2883" type="standard" depart="1885.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2884" type="standard" depart="1886.90" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2885" type="standard" depart="1886.94" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2886" type="standard" depart="1888.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2887" type="standard" depart="1888.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2888" type="standard" depart="1889.01" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2889" type="standard" depart="1889.42" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2890" type="standard" depart="1889.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2891" type="standard" depart="1890.25" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2892" type="standard" depart="1890.31" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2893" type="standard" depart="1890.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_2894" type="standard" depart="1890.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2895" type="standard" depart="1890.92" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_2896" type="standard" depart="1891.41" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2897" type="standard" depart="1891.71" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2898" type="standard" depart="1891.83" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2899" type="standard" depart="1892.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2900" type="standard" depart="1893.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2901" type="standard" depart="1894.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2902" type="standard" depart="1894.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2903" type="standard" depart="1894.07" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2904" type="standard" depart="1894.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2905" type="standard" depart="1894.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2906" type="standard" depart="1894.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2907" type="standard" depart="1895.54" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2908" type="standard" depart="1897.79" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2909" type="standard" depart="1897.91" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2910" type="standard" depart="1899.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2911" type="standard" depart="1899.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2912" type="standard" depart="1899.34" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2913" type="standard" depart="1900.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2914" type="standard" depart="1900.12" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2915" type="standard" depart="1900.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2916" type="standard" depart="1900.66" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2917" type="standard" depart="1901.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2918" type="standard" depart="1902.70" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2919" type="standard" depart="1905.48" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2920" type="standard" depart="1905.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2921" type="standard" depart="1905.59" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2922" type="standard" depart="1905.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2923" type="standard" depart="1905.75" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2924" type="standard" depart="1907.46" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2925" type="standard" depart="1907.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2926" type="standard" depart="1907.76" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2927" type="standard" depart="1908.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2928" type="standard" depart="1909.39" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2929" type="standard" depart="1911.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2930" type="standard" depart="1913.71" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2931" type="standard" depart="1915.15" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2932" type="standard" depart="1915.28" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_2933" type="standard" depart="1915.82" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2934" type="standard" depart="1919.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2935" type="standard" depart="1919.73" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2936" type="standard" depart="1920.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2937" type="standard" depart="1920.93" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2938" type="standard" depart="1921.17" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2939" type="standard" depart="1921.95" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2940" type="standard" depart="1923.15" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2941" type="standard" depart="1923.15" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2942" type="standard" depart="1923.17" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2943" type="standard" depart="1923.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2944" type="standard" depart="1924.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2945" type="standard" depart="1924.69" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2946" type="standard" depart="1924.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2947" type="standard" depart="1924.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2948" type="standard" depart="1924.95" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2949" type="standard" depart="1925.04" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2950" type="standard" depart="1925.95" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_2951" type="standard" depart="1928.39" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_2952" type="standard" depart="1929.50" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_2953" type="standard" depart="1930.16" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2954" type="standard" depart="1930.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2955" type="standard" depart="1930.60" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2956" type="standard" depart="1933.54" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2957" type="standard" depart="1934.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2958" type="standard" depart="1934.54" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2959" type="standard" depart="1936.65" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2960" type="standard" depart="1936.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2961" type="standard" depart="1937.51" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2962" type="standard" depart="1938.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2963" type="standard" depart="1939.30" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2964" type="standard" depart="1939.31" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2965" type="standard" depart="1939.52" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2966" type="standard" depart="1939.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2967" type="standard" depart="1940.24" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2968" type="standard" depart="1940.57" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2969" type="standard" depart="1943.61" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2970" type="standard" depart="1945.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2971" type="standard" depart="1945.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2972" type="standard" depart="1946.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_2973" type="standard" depart="1947.02" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2974" type="standard" depart="1948.55" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2975" type="standard" depart="1949.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2976" type="standard" depart="1949.21" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2977" type="standard" depart="1949.22" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2978" type="standard" depart="1949.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2979" type="standard" depart="1949.26" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2980" type="standard" depart="1949.42" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2981" type="standard" depart="1949.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2982" type="standard" depart="1949.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2983" type="standard" depart="1949.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2984" type="standard" depart="1950.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_2985" type="standard" depart="1950.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2986" type="standard" depart="1950.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2987" type="standard" depart="1951.23" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2988" type="standard" depart="1953.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2989" type="standard" depart="1953.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2990" type="standard" depart="1953.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2991" type="standard" depart="1954.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2992" type="standard" depart="1954.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_2993" type="standard" depart="1955.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2994" type="standard" depart="1955.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2995" type="standard" depart="1956.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_2996" type="standard" depart="1956.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_2997" type="standard" depart="1957.43" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2998" type="standard" depart="1958.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_2999" type="standard" depart="1958.77" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3000" type="standard" depart="1959.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3001" type="standard" depart="1961.27" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3002" type="standard" depart="1963.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3003" type="standard" depart="1963.78" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3004" type="standard" depart="1964.18" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3005" type="standard" depart="1964.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3006" type="standard" depart="1964.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3007" type="standard" depart="1964.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3008" type="standard" depart="1964.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3009" type="standard" depart="1966.59" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3010" type="standard" depart="1966.67" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3011" type="standard" depart="1967.88" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3012" type="standard" depart="1968.00" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3013" type="standard" depart="1968.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3014" type="standard" depart="1968.30" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3015" type="standard" depart="1968.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3016" type="standard" depart="1968.68" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3017" type="standard" depart="1969.38" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3018" type="standard" depart="1969.87" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3019" type="standard" depart="1969.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3020" type="standard" depart="1969.98" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3021" type="standard" depart="1970.01" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3022" type="standard" depart="1971.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3023" type="standard" depart="1971.55" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3024" type="standard" depart="1971.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3025" type="standard" depart="1972.17" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3026" type="standard" depart="1973.42" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3027" type="standard" depart="1974.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3028" type="standard" depart="1975.48" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3029" type="standard" depart="1975.56" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3030" type="standard" depart="1975.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3031" type="standard" depart="1975.82" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3032" type="standard" depart="1975.82" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3033" type="standard" depart="1976.57" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3034" type="standard" depart="1978.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3035" type="standard" depart="1978.64" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3036" type="standard" depart="1978.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3037" type="standard" depart="1978.83" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3038" type="standard" depart="1979.13" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3039" type="standard" depart="1979.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3040" type="standard" depart="1979.44" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3041" type="standard" depart="1979.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3042" type="standard" depart="1979.80" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3043" type="standard" depart="1979.88" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3044" type="standard" depart="1979.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3045" type="standard" depart="1980.33" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3046" type="standard" depart="1982.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3047" type="standard" depart="1983.07" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3048" type="standard" depart="1983.36" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3049" type="standard" depart="1983.44" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3050" type="standard" depart="1984.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3051" type="standard" depart="1985.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3052" type="standard" depart="1985.28" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3053" type="standard" depart="1985.30" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3054" type="standard" depart="1986.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3055" type="standard" depart="1986.87" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3056" type="standard" depart="1987.01" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3057" type="standard" depart="1987.01" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3058" type="standard" depart="1987.10" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3059" type="standard" depart="1987.14" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3060" type="standard" depart="1987.27" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3061" type="standard" depart="1987.31" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3062" type="standard" depart="1988.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3063" type="standard" depart="1989.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3064" type="standard" depart="1989.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3065" type="standard" depart="1989.18" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3066" type="standard" depart="1990.40" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3067" type="standard" depart="1990.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3068" type="standard" depart="1991.04" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3069" type="standard" depart="1992.59" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3070" type="standard" depart="1992.71" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3071" type="standard" depart="1993.53" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3072" type="standard" depart="1993.65" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3073" type="standard" depart="1993.99" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3074" type="standard" depart="1994.71" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3075" type="standard" depart="1994.71" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3076" type="standard" depart="1997.49" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3077" type="standard" depart="1998.43" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3078" type="standard" depart="1998.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3079" type="standard" depart="1998.63" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3080" type="standard" depart="1998.69" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3081" type="standard" depart="1998.74" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3082" type="standard" depart="1999.18" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3083" type="standard" depart="1999.77" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3084" type="standard" depart="1999.78" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3085" type="standard" depart="2000.17" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3086" type="standard" depart="2003.59" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3087" type="standard" depart="2004.59" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3088" type="standard" depart="2004.59" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3089" type="standard" depart="2004.61" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3090" type="standard" depart="2004.74" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3091" type="standard" depart="2006.41" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3092" type="standard" depart="2007.31" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3093" type="standard" depart="2007.53" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3094" type="standard" depart="2008.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3095" type="standard" depart="2008.33" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3096" type="standard" depart="2008.44" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3097" type="standard" depart="2009.66" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3098" type="standard" depart="2009.72" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3099" type="standard" depart="2011.63" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3100" type="standard" depart="2014.59" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3101" type="standard" depart="2017.54" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3102" type="standard" depart="2018.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3103" type="standard" depart="2018.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3104" type="standard" depart="2018.51" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3105" type="standard" depart="2018.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3106" type="standard" depart="2018.82" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3107" type="standard" depart="2018.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3108" type="standard" depart="2020.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3109" type="standard" depart="2020.61" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3110" type="standard" depart="2020.88" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3111" type="standard" depart="2021.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3112" type="standard" depart="2021.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3113" type="standard" depart="2021.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3114" type="standard" depart="2023.60" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3115" type="standard" depart="2023.68" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_3116" type="standard" depart="2024.48" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3117" type="standard" depart="2024.86" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3118" type="standard" depart="2025.05" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3119" type="standard" depart="2026.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3120" type="standard" depart="2027.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3121" type="standard" depart="2027.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3122" type="standard" depart="2027.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3123" type="standard" depart="2027.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3124" type="standard" depart="2028.01" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3125" type="standard" depart="2028.09" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3126" type="standard" depart="2028.33" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3127" type="standard" depart="2028.37" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3128" type="standard" depart="2028.77" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3129" type="standard" depart="2029.49" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3130" type="standard" depart="2029.50" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3131" type="standard" depart="2030.38" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3132" type="standard" depart="2031.15" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3133" type="standard" depart="2031.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3134" type="standard" depart="2032.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3135" type="standard" depart="2032.94" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3136" type="standard" depart="2033.30" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3137" type="standard" depart="2035.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3138" type="standard" depart="2035.34" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3139" type="standard" depart="2035.45" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3140" type="standard" depart="2035.98" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3141" type="standard" depart="2037.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3142" type="standard" depart="2038.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3143" type="standard" depart="2039.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3144" type="standard" depart="2040.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3145" type="standard" depart="2041.11" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3146" type="standard" depart="2041.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3147" type="standard" depart="2041.61" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3148" type="standard" depart="2041.80" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3149" type="standard" depart="2041.82" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3150" type="standard" depart="2042.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3151" type="standard" depart="2042.57" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3152" type="standard" depart="2042.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3153" type="standard" depart="2044.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3154" type="standard" depart="2044.44" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3155" type="standard" depart="2044.88" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3156" type="standard" depart="2044.99" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3157" type="standard" depart="2045.43" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3158" type="standard" depart="2045.58" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3159" type="standard" depart="2045.79" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3160" type="standard" depart="2045.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3161" type="standard" depart="2046.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3162" type="standard" depart="2046.33" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3163" type="standard" depart="2048.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3164" type="standard" depart="2050.08" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3165" type="standard" depart="2050.60" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3166" type="standard" depart="2050.86" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3167" type="standard" depart="2051.27" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3168" type="standard" depart="2051.33" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3169" type="standard" depart="2051.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3170" type="standard" depart="2052.11" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3171" type="standard" depart="2052.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3172" type="standard" depart="2053.52" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3173" type="standard" depart="2054.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3174" type="standard" depart="2055.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3175" type="standard" depart="2055.95" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3176" type="standard" depart="2058.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3177" type="standard" depart="2060.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3178" type="standard" depart="2060.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3179" type="standard" depart="2061.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3180" type="standard" depart="2061.40" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3181" type="standard" depart="2062.33" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3182" type="standard" depart="2062.40" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3183" type="standard" depart="2062.71" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3184" type="standard" depart="2067.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3185" type="standard" depart="2068.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3186" type="standard" depart="2068.21" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3187" type="standard" depart="2068.46" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3188" type="standard" depart="2068.58" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3189" type="standard" depart="2068.70" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3190" type="standard" depart="2069.04" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3191" type="standard" depart="2069.43" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3192" type="standard" depart="2069.75" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3193" type="standard" depart="2071.26" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3194" type="standard" depart="2071.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3195" type="standard" depart="2072.41" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3196" type="standard" depart="2074.03" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3197" type="standard" depart="2075.16" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3198" type="standard" depart="2075.26" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3199" type="standard" depart="2075.31" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3200" type="standard" depart="2075.75" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3201" type="standard" depart="2077.89" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3202" type="standard" depart="2077.89" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3203" type="standard" depart="2077.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3204" type="standard" depart="2078.98" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3205" type="standard" depart="2079.94" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3206" type="standard" depart="2080.17" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3207" type="standard" depart="2082.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3208" type="standard" depart="2083.52" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3209" type="standard" depart="2083.59" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3210" type="standard" depart="2086.74" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3211" type="standard" depart="2087.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3212" type="standard" depart="2088.41" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3213" type="standard" depart="2088.41" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3214" type="standard" depart="2088.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3215" type="standard" depart="2088.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3216" type="standard" depart="2088.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3217" type="standard" depart="2088.87" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3218" type="standard" depart="2090.38" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3219" type="standard" depart="2090.55" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3220" type="standard" depart="2090.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3221" type="standard" depart="2091.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3222" type="standard" depart="2091.89" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3223" type="standard" depart="2091.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3224" type="standard" depart="2092.41" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3225" type="standard" depart="2093.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3226" type="standard" depart="2093.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3227" type="standard" depart="2093.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3228" type="standard" depart="2093.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3229" type="standard" depart="2093.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3230" type="standard" depart="2093.77" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3231" type="standard" depart="2094.18" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3232" type="standard" depart="2094.28" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3233" type="standard" depart="2094.52" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3234" type="standard" depart="2094.64" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3235" type="standard" depart="2094.64" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3236" type="standard" depart="2096.68" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3237" type="standard" depart="2097.20" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3238" type="standard" depart="2097.65" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3239" type="standard" depart="2097.75" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3240" type="standard" depart="2097.78" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3241" type="standard" depart="2097.80" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3242" type="standard" depart="2097.94" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3243" type="standard" depart="2098.70" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3244" type="standard" depart="2098.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3245" type="standard" depart="2099.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3246" type="standard" depart="2099.37" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3247" type="standard" depart="2099.39" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3248" type="standard" depart="2099.41" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3249" type="standard" depart="2099.41" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3250" type="standard" depart="2099.43" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3251" type="standard" depart="2099.45" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3252" type="standard" depart="2099.49" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3253" type="standard" depart="2099.67" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3254" type="standard" depart="2099.79" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3255" type="standard" depart="2099.82" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3256" type="standard" depart="2099.86" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3257" type="standard" depart="2099.97" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3258" type="standard" depart="2100.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3259" type="standard" depart="2100.01" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3260" type="standard" depart="2100.27" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3261" type="standard" depart="2100.69" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3262" type="standard" depart="2100.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3263" type="standard" depart="2101.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3264" type="standard" depart="2101.62" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3265" type="standard" depart="2101.62" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3266" type="standard" depart="2101.80" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3267" type="standard" depart="2101.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3268" type="standard" depart="2101.94" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3269" type="standard" depart="2102.32" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3270" type="standard" depart="2102.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3271" type="standard" depart="2102.65" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3272" type="standard" depart="2103.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3273" type="standard" depart="2103.05" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3274" type="standard" depart="2103.08" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3275" type="standard" depart="2103.88" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3276" type="standard" depart="2105.22" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3277" type="standard" depart="2106.03" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3278" type="standard" depart="2106.03" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3279" type="standard" depart="2106.04" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3280" type="standard" depart="2106.11" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3281" type="standard" depart="2106.84" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3282" type="standard" depart="2106.84" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3283" type="standard" depart="2106.85" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3284" type="standard" depart="2107.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3285" type="standard" depart="2107.97" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3286" type="standard" depart="2108.83" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3287" type="standard" depart="2108.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3288" type="standard" depart="2109.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3289" type="standard" depart="2110.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3290" type="standard" depart="2111.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3291" type="standard" depart="2113.24" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3292" type="standard" depart="2113.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3293" type="standard" depart="2114.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3294" type="standard" depart="2114.97" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3295" type="standard" depart="2115.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3296" type="standard" depart="2115.15" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3297" type="standard" depart="2115.15" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3298" type="standard" depart="2115.98" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3299" type="standard" depart="2116.23" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3300" type="standard" depart="2118.61" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3301" type="standard" depart="2119.78" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3302" type="standard" depart="2119.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3303" type="standard" depart="2120.26" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3304" type="standard" depart="2120.42" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3305" type="standard" depart="2120.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3306" type="standard" depart="2120.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3307" type="standard" depart="2120.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3308" type="standard" depart="2121.19" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3309" type="standard" depart="2121.75" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3310" type="standard" depart="2122.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3311" type="standard" depart="2122.30" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3312" type="standard" depart="2122.45" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3313" type="standard" depart="2122.75" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3314" type="standard" depart="2122.85" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3315" type="standard" depart="2124.42" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3316" type="standard" depart="2124.42" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3317" type="standard" depart="2124.88" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3318" type="standard" depart="2125.01" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3319" type="standard" depart="2126.43" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3320" type="standard" depart="2126.44" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3321" type="standard" depart="2128.21" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3322" type="standard" depart="2128.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3323" type="standard" depart="2128.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3324" type="standard" depart="2128.37" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3325" type="standard" depart="2128.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3326" type="standard" depart="2128.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3327" type="standard" depart="2128.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3328" type="standard" depart="2132.07" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3329" type="standard" depart="2132.72" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3330" type="standard" depart="2134.12" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3331" type="standard" depart="2134.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3332" type="standard" depart="2135.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3333" type="standard" depart="2136.10" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3334" type="standard" depart="2136.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3335" type="standard" depart="2136.89" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3336" type="standard" depart="2137.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3337" type="standard" depart="2138.41" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3338" type="standard" depart="2139.07" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3339" type="standard" depart="2139.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3340" type="standard" depart="2141.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3341" type="standard" depart="2141.49" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3342" type="standard" depart="2142.88" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3343" type="standard" depart="2143.97" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3344" type="standard" depart="2144.20" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3345" type="standard" depart="2144.65" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3346" type="standard" depart="2145.02" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3347" type="standard" depart="2145.67" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3348" type="standard" depart="2146.75" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3349" type="standard" depart="2148.72" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3350" type="standard" depart="2148.85" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3351" type="standard" depart="2149.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3352" type="standard" depart="2151.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3353" type="standard" depart="2152.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3354" type="standard" depart="2152.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3355" type="standard" depart="2153.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3356" type="standard" depart="2153.11" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3357" type="standard" depart="2153.31" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3358" type="standard" depart="2155.57" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3359" type="standard" depart="2155.78" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3360" type="standard" depart="2156.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3361" type="standard" depart="2157.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3362" type="standard" depart="2157.81" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3363" type="standard" depart="2157.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3364" type="standard" depart="2157.90" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3365" type="standard" depart="2158.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3366" type="standard" depart="2158.44" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3367" type="standard" depart="2158.95" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3368" type="standard" depart="2159.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3369" type="standard" depart="2159.45" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3370" type="standard" depart="2160.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3371" type="standard" depart="2160.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3372" type="standard" depart="2161.12" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3373" type="standard" depart="2161.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3374" type="standard" depart="2161.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3375" type="standard" depart="2162.07" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3376" type="standard" depart="2162.22" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3377" type="standard" depart="2163.09" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3378" type="standard" depart="2163.09" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3379" type="standard" depart="2163.56" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3380" type="standard" depart="2163.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3381" type="standard" depart="2163.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3382" type="standard" depart="2164.13" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3383" type="standard" depart="2164.25" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3384" type="standard" depart="2164.49" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3385" type="standard" depart="2165.09" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3386" type="standard" depart="2169.05" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3387" type="standard" depart="2169.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3388" type="standard" depart="2169.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3389" type="standard" depart="2169.79" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3390" type="standard" depart="2170.34" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3391" type="standard" depart="2170.75" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3392" type="standard" depart="2172.23" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3393" type="standard" depart="2172.86" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3394" type="standard" depart="2173.03" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3395" type="standard" depart="2173.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3396" type="standard" depart="2173.34" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3397" type="standard" depart="2173.79" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3398" type="standard" depart="2174.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3399" type="standard" depart="2174.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3400" type="standard" depart="2174.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3401" type="standard" depart="2174.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3402" type="standard" depart="2174.52" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3403" type="standard" depart="2176.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3404" type="standard" depart="2176.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3405" type="standard" depart="2176.98" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3406" type="standard" depart="2178.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3407" type="standard" depart="2178.84" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3408" type="standard" depart="2179.53" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3409" type="standard" depart="2179.84" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3410" type="standard" depart="2180.53" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3411" type="standard" depart="2180.71" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3412" type="standard" depart="2181.34" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3413" type="standard" depart="2182.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3414" type="standard" depart="2182.84" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3415" type="standard" depart="2183.26" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3416" type="standard" depart="2184.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3417" type="standard" depart="2184.42" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3418" type="standard" depart="2184.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3419" type="standard" depart="2185.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3420" type="standard" depart="2185.16" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3421" type="standard" depart="2185.16" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3422" type="standard" depart="2186.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3423" type="standard" depart="2186.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3424" type="standard" depart="2186.52" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3425" type="standard" depart="2186.75" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3426" type="standard" depart="2186.90" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3427" type="standard" depart="2186.90" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3428" type="standard" depart="2186.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3429" type="standard" depart="2188.82" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3430" type="standard" depart="2189.06" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3431" type="standard" depart="2190.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3432" type="standard" depart="2190.99" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3433" type="standard" depart="2193.30" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3434" type="standard" depart="2195.13" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3435" type="standard" depart="2195.20" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3436" type="standard" depart="2195.83" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3437" type="standard" depart="2196.16" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3438" type="standard" depart="2196.34" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3439" type="standard" depart="2196.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3440" type="standard" depart="2196.95" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3441" type="standard" depart="2198.02" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3442" type="standard" depart="2199.13" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3443" type="standard" depart="2199.70" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3444" type="standard" depart="2200.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3445" type="standard" depart="2200.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3446" type="standard" depart="2200.76" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3447" type="standard" depart="2205.03" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3448" type="standard" depart="2207.34" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3449" type="standard" depart="2207.67" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3450" type="standard" depart="2208.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3451" type="standard" depart="2208.98" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3452" type="standard" depart="2209.04" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3453" type="standard" depart="2209.42" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3454" type="standard" depart="2209.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3455" type="standard" depart="2209.82" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3456" type="standard" depart="2209.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3457" type="standard" depart="2210.26" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3458" type="standard" depart="2210.75" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3459" type="standard" depart="2210.76" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3460" type="standard" depart="2210.78" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3461" type="standard" depart="2210.84" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3462" type="standard" depart="2210.92" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3463" type="standard" depart="2213.03" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3464" type="standard" depart="2213.58" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3465" type="standard" depart="2215.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3466" type="standard" depart="2216.12" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3467" type="standard" depart="2216.99" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3468" type="standard" depart="2217.54" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3469" type="standard" depart="2217.56" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3470" type="standard" depart="2217.71" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3471" type="standard" depart="2218.47" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3472" type="standard" depart="2218.58" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3473" type="standard" depart="2218.62" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3474" type="standard" depart="2219.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3475" type="standard" depart="2220.77" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3476" type="standard" depart="2221.83" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3477" type="standard" depart="2221.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3478" type="standard" depart="2222.65" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3479" type="standard" depart="2223.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3480" type="standard" depart="2225.77" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3481" type="standard" depart="2225.78" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3482" type="standard" depart="2226.57" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3483" type="standard" depart="2227.00" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3484" type="standard" depart="2228.38" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3485" type="standard" depart="2228.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3486" type="standard" depart="2229.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3487" type="standard" depart="2229.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3488" type="standard" depart="2232.27" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3489" type="standard" depart="2232.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3490" type="standard" depart="2232.55" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3491" type="standard" depart="2234.11" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3492" type="standard" depart="2234.17" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3493" type="standard" depart="2234.34" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3494" type="standard" depart="2234.34" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3495" type="standard" depart="2234.55" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3496" type="standard" depart="2234.79" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3497" type="standard" depart="2236.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3498" type="standard" depart="2236.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3499" type="standard" depart="2237.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3500" type="standard" depart="2238.12" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3501" type="standard" depart="2238.15" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3502" type="standard" depart="2238.17" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3503" type="standard" depart="2239.96" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3504" type="standard" depart="2240.89" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3505" type="standard" depart="2240.95" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3506" type="standard" depart="2241.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3507" type="standard" depart="2241.30" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3508" type="standard" depart="2241.62" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3509" type="standard" depart="2241.85" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3510" type="standard" depart="2242.42" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3511" type="standard" depart="2242.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3512" type="standard" depart="2243.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3513" type="standard" depart="2244.91" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3514" type="standard" depart="2247.13" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3515" type="standard" depart="2247.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3516" type="standard" depart="2247.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3517" type="standard" depart="2247.78" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3518" type="standard" depart="2248.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3519" type="standard" depart="2248.43" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3520" type="standard" depart="2248.64" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3521" type="standard" depart="2249.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3522" type="standard" depart="2249.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3523" type="standard" depart="2249.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3524" type="standard" depart="2250.22" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3525" type="standard" depart="2251.76" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3526" type="standard" depart="2252.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3527" type="standard" depart="2253.09" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3528" type="standard" depart="2254.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3529" type="standard" depart="2257.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3530" type="standard" depart="2257.82" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3531" type="standard" depart="2257.93" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3532" type="standard" depart="2258.74" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3533" type="standard" depart="2258.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3534" type="standard" depart="2259.50" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3535" type="standard" depart="2260.25" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3536" type="standard" depart="2261.12" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3537" type="standard" depart="2261.12" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3538" type="standard" depart="2262.17" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3539" type="standard" depart="2262.75" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3540" type="standard" depart="2262.90" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3541" type="standard" depart="2262.90" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3542" type="standard" depart="2263.15" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3543" type="standard" depart="2266.91" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3544" type="standard" depart="2267.08" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3545" type="standard" depart="2267.43" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3546" type="standard" depart="2267.95" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3547" type="standard" depart="2268.81" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3548" type="standard" depart="2268.94" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3549" type="standard" depart="2269.42" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3550" type="standard" depart="2269.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3551" type="standard" depart="2269.90" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3552" type="standard" depart="2270.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3553" type="standard" depart="2271.06" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3554" type="standard" depart="2271.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3555" type="standard" depart="2271.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3556" type="standard" depart="2272.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3557" type="standard" depart="2275.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3558" type="standard" depart="2279.62" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3559" type="standard" depart="2280.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3560" type="standard" depart="2280.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3561" type="standard" depart="2280.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3562" type="standard" depart="2280.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3563" type="standard" depart="2280.30" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3564" type="standard" depart="2280.98" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3565" type="standard" depart="2283.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3566" type="standard" depart="2284.27" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3567" type="standard" depart="2284.56" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3568" type="standard" depart="2285.25" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3569" type="standard" depart="2285.81" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3570" type="standard" depart="2286.38" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3571" type="standard" depart="2286.92" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3572" type="standard" depart="2289.40" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3573" type="standard" depart="2289.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3574" type="standard" depart="2291.29" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3575" type="standard" depart="2292.68" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3576" type="standard" depart="2293.08" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3577" type="standard" depart="2294.09" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3578" type="standard" depart="2294.09" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3579" type="standard" depart="2294.27" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3580" type="standard" depart="2294.85" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3581" type="standard" depart="2295.41" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3582" type="standard" depart="2296.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3583" type="standard" depart="2297.03" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3584" type="standard" depart="2297.83" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3585" type="standard" depart="2298.90" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3586" type="standard" depart="2299.34" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3587" type="standard" depart="2300.48" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3588" type="standard" depart="2300.65" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3589" type="standard" depart="2300.96" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3590" type="standard" depart="2301.04" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3591" type="standard" depart="2302.41" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3592" type="standard" depart="2302.95" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3593" type="standard" depart="2303.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3594" type="standard" depart="2303.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3595" type="standard" depart="2303.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3596" type="standard" depart="2303.50" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3597" type="standard" depart="2303.56" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3598" type="standard" depart="2303.66" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3599" type="standard" depart="2303.66" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3600" type="standard" depart="2304.11" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3601" type="standard" depart="2305.86" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3602" type="standard" depart="2307.78" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3603" type="standard" depart="2307.79" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3604" type="standard" depart="2308.54" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3605" type="standard" depart="2311.07" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3606" type="standard" depart="2311.91" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3607" type="standard" depart="2315.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3608" type="standard" depart="2316.19" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3609" type="standard" depart="2316.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3610" type="standard" depart="2316.39" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3611" type="standard" depart="2316.79" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3612" type="standard" depart="2317.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3613" type="standard" depart="2318.67" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3614" type="standard" depart="2319.35" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3615" type="standard" depart="2320.59" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3616" type="standard" depart="2321.25" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3617" type="standard" depart="2321.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3618" type="standard" depart="2322.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3619" type="standard" depart="2322.76" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3620" type="standard" depart="2322.76" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3621" type="standard" depart="2323.28" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3622" type="standard" depart="2323.28" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3623" type="standard" depart="2323.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3624" type="standard" depart="2324.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3625" type="standard" depart="2325.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3626" type="standard" depart="2326.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3627" type="standard" depart="2327.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3628" type="standard" depart="2327.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3629" type="standard" depart="2327.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3630" type="standard" depart="2329.10" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3631" type="standard" depart="2329.11" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3632" type="standard" depart="2329.25" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3633" type="standard" depart="2329.54" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3634" type="standard" depart="2330.03" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3635" type="standard" depart="2330.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3636" type="standard" depart="2330.14" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3637" type="standard" depart="2331.40" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3638" type="standard" depart="2331.41" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3639" type="standard" depart="2332.14" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_3640" type="standard" depart="2334.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3641" type="standard" depart="2334.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3642" type="standard" depart="2335.39" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3643" type="standard" depart="2335.69" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3644" type="standard" depart="2335.78" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3645" type="standard" depart="2335.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3646" type="standard" depart="2336.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3647" type="standard" depart="2336.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3648" type="standard" depart="2336.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3649" type="standard" depart="2336.32" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3650" type="standard" depart="2336.34" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3651" type="standard" depart="2336.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3652" type="standard" depart="2336.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3653" type="standard" depart="2336.93" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3654" type="standard" depart="2337.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3655" type="standard" depart="2338.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3656" type="standard" depart="2339.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3657" type="standard" depart="2339.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3658" type="standard" depart="2339.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3659" type="standard" depart="2340.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3660" type="standard" depart="2340.54" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3661" type="standard" depart="2341.26" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3662" type="standard" depart="2341.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_3663" type="standard" depart="2341.49" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3664" type="standard" depart="2342.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3665" type="standard" depart="2342.76" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3666" type="standard" depart="2343.97" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3667" type="standard" depart="2344.03" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3668" type="standard" depart="2344.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3669" type="standard" depart="2344.18" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3670" type="standard" depart="2344.74" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3671" type="standard" depart="2344.78" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3672" type="standard" depart="2346.12" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3673" type="standard" depart="2346.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3674" type="standard" depart="2346.77" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3675" type="standard" depart="2349.30" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3676" type="standard" depart="2349.88" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3677" type="standard" depart="2351.23" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3678" type="standard" depart="2351.25" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3679" type="standard" depart="2352.26" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3680" type="standard" depart="2352.62" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3681" type="standard" depart="2353.89" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3682" type="standard" depart="2355.78" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3683" type="standard" depart="2357.14" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3684" type="standard" depart="2358.66" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3685" type="standard" depart="2359.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3686" type="standard" depart="2360.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3687" type="standard" depart="2360.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3688" type="standard" depart="2361.30" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3689" type="standard" depart="2361.32" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3690" type="standard" depart="2361.50" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3691" type="standard" depart="2362.83" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3692" type="standard" depart="2363.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3693" type="standard" depart="2364.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3694" type="standard" depart="2366.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3695" type="standard" depart="2366.23" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3696" type="standard" depart="2366.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3697" type="standard" depart="2367.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3698" type="standard" depart="2368.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3699" type="standard" depart="2369.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3700" type="standard" depart="2369.59" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3701" type="standard" depart="2369.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3702" type="standard" depart="2369.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3703" type="standard" depart="2370.64" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3704" type="standard" depart="2372.41" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3705" type="standard" depart="2372.62" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3706" type="standard" depart="2372.98" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3707" type="standard" depart="2374.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3708" type="standard" depart="2374.52" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3709" type="standard" depart="2375.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3710" type="standard" depart="2375.63" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3711" type="standard" depart="2376.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3712" type="standard" depart="2376.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3713" type="standard" depart="2377.93" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3714" type="standard" depart="2378.16" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3715" type="standard" depart="2379.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3716" type="standard" depart="2383.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3717" type="standard" depart="2383.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3718" type="standard" depart="2384.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3719" type="standard" depart="2385.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3720" type="standard" depart="2385.44" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3721" type="standard" depart="2385.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3722" type="standard" depart="2386.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3723" type="standard" depart="2386.32" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3724" type="standard" depart="2386.33" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3725" type="standard" depart="2386.72" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3726" type="standard" depart="2389.65" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3727" type="standard" depart="2390.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3728" type="standard" depart="2390.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3729" type="standard" depart="2391.77" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3730" type="standard" depart="2392.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3731" type="standard" depart="2392.24" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3732" type="standard" depart="2392.34" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3733" type="standard" depart="2392.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3734" type="standard" depart="2393.39" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3735" type="standard" depart="2394.13" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3736" type="standard" depart="2394.18" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3737" type="standard" depart="2395.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3738" type="standard" depart="2396.86" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3739" type="standard" depart="2397.38" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3740" type="standard" depart="2397.79" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3741" type="standard" depart="2397.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3742" type="standard" depart="2398.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3743" type="standard" depart="2399.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3744" type="standard" depart="2399.10" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3745" type="standard" depart="2399.38" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3746" type="standard" depart="2399.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3747" type="standard" depart="2399.87" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3748" type="standard" depart="2399.91" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3749" type="standard" depart="2399.99" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3750" type="standard" depart="2400.00" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3751" type="standard" depart="2400.45" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3752" type="standard" depart="2403.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3753" type="standard" depart="2403.78" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3754" type="standard" depart="2405.10" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3755" type="standard" depart="2405.60" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3756" type="standard" depart="2405.66" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3757" type="standard" depart="2408.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3758" type="standard" depart="2408.30" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3759" type="standard" depart="2410.80" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3760" type="standard" depart="2414.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3761" type="standard" depart="2414.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3762" type="standard" depart="2414.91" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3763" type="standard" depart="2414.91" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3764" type="standard" depart="2416.63" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3765" type="standard" depart="2416.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3766" type="standard" depart="2416.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3767" type="standard" depart="2416.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3768" type="standard" depart="2417.60" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3769" type="standard" depart="2417.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3770" type="standard" depart="2417.94" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3771" type="standard" depart="2418.09" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3772" type="standard" depart="2418.90" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3773" type="standard" depart="2421.03" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3774" type="standard" depart="2421.45" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3775" type="standard" depart="2421.99" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3776" type="standard" depart="2424.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3777" type="standard" depart="2425.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3778" type="standard" depart="2425.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3779" type="standard" depart="2425.52" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3780" type="standard" depart="2425.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3781" type="standard" depart="2425.67" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3782" type="standard" depart="2425.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3783" type="standard" depart="2426.44" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3784" type="standard" depart="2426.73" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3785" type="standard" depart="2426.73" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3786" type="standard" depart="2426.91" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3787" type="standard" depart="2427.52" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3788" type="standard" depart="2427.69" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3789" type="standard" depart="2428.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3790" type="standard" depart="2430.03" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3791" type="standard" depart="2431.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3792" type="standard" depart="2432.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3793" type="standard" depart="2433.05" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3794" type="standard" depart="2433.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3795" type="standard" depart="2433.81" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3796" type="standard" depart="2433.82" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3797" type="standard" depart="2437.59" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3798" type="standard" depart="2437.61" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3799" type="standard" depart="2438.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3800" type="standard" depart="2438.67" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3801" type="standard" depart="2439.80" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3802" type="standard" depart="2440.16" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3803" type="standard" depart="2440.48" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3804" type="standard" depart="2440.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3805" type="standard" depart="2440.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3806" type="standard" depart="2441.28" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3807" type="standard" depart="2441.61" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3808" type="standard" depart="2441.98" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3809" type="standard" depart="2442.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3810" type="standard" depart="2442.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3811" type="standard" depart="2442.51" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3812" type="standard" depart="2443.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3813" type="standard" depart="2443.55" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3814" type="standard" depart="2443.62" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3815" type="standard" depart="2445.07" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3816" type="standard" depart="2446.45" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3817" type="standard" depart="2446.45" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3818" type="standard" depart="2446.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3819" type="standard" depart="2448.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3820" type="standard" depart="2448.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3821" type="standard" depart="2448.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3822" type="standard" depart="2448.91" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3823" type="standard" depart="2449.74" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_3824" type="standard" depart="2449.74" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3825" type="standard" depart="2450.12" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3826" type="standard" depart="2450.27" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3827" type="standard" depart="2452.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3828" type="standard" depart="2453.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3829" type="standard" depart="2453.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3830" type="standard" depart="2454.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3831" type="standard" depart="2455.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3832" type="standard" depart="2457.33" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3833" type="standard" depart="2457.51" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3834" type="standard" depart="2459.96" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3835" type="standard" depart="2460.32" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3836" type="standard" depart="2460.58" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3837" type="standard" depart="2461.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3838" type="standard" depart="2461.64" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3839" type="standard" depart="2461.96" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3840" type="standard" depart="2463.04" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3841" type="standard" depart="2463.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3842" type="standard" depart="2467.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3843" type="standard" depart="2469.39" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3844" type="standard" depart="2469.88" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3845" type="standard" depart="2470.55" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3846" type="standard" depart="2470.74" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3847" type="standard" depart="2470.92" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3848" type="standard" depart="2472.51" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3849" type="standard" depart="2474.51" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3850" type="standard" depart="2474.56" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3851" type="standard" depart="2474.58" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3852" type="standard" depart="2474.79" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3853" type="standard" depart="2474.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3854" type="standard" depart="2475.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3855" type="standard" depart="2475.79" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3856" type="standard" depart="2476.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3857" type="standard" depart="2476.34" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3858" type="standard" depart="2476.34" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3859" type="standard" depart="2476.36" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_3860" type="standard" depart="2476.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3861" type="standard" depart="2478.89" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3862" type="standard" depart="2479.30" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3863" type="standard" depart="2480.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3864" type="standard" depart="2480.98" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3865" type="standard" depart="2481.87" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3866" type="standard" depart="2482.86" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3867" type="standard" depart="2484.78" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_3868" type="standard" depart="2485.29" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3869" type="standard" depart="2486.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3870" type="standard" depart="2486.79" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3871" type="standard" depart="2486.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3872" type="standard" depart="2487.41" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3873" type="standard" depart="2489.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3874" type="standard" depart="2490.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3875" type="standard" depart="2491.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3876" type="standard" depart="2491.44" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3877" type="standard" depart="2493.08" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3878" type="standard" depart="2496.08" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3879" type="standard" depart="2496.14" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3880" type="standard" depart="2496.50" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3881" type="standard" depart="2497.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3882" type="standard" depart="2498.70" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3883" type="standard" depart="2499.92" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3884" type="standard" depart="2499.92" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3885" type="standard" depart="2501.77" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3886" type="standard" depart="2501.85" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3887" type="standard" depart="2502.47" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3888" type="standard" depart="2503.89" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3889" type="standard" depart="2506.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3890" type="standard" depart="2507.47" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3891" type="standard" depart="2508.22" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_3892" type="standard" depart="2508.22" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_3893" type="standard" depart="2508.49" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3894" type="standard" depart="2508.49" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_3895" type="standard" depart="2509.78" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3896" type="standard" depart="2510.18" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3897" type="standard" depart="2511.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3898" type="standard" depart="2513.13" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3899" type="standard" depart="2513.29" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3900" type="standard" depart="2513.66" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3901" type="standard" depart="2514.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3902" type="standard" depart="2517.30" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3903" type="standard" depart="2519.97" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3904" type="standard" depart="2520.76" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3905" type="standard" depart="2521.43" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3906" type="standard" depart="2521.68" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3907" type="standard" depart="2522.24" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3908" type="standard" depart="2524.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3909" type="standard" depart="2527.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3910" type="standard" depart="2527.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3911" type="standard" depart="2529.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3912" type="standard" depart="2529.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3913" type="standard" depart="2531.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3914" type="standard" depart="2531.33" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3915" type="standard" depart="2531.41" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3916" type="standard" depart="2532.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3917" type="standard" depart="2534.83" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3918" type="standard" depart="2535.28" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3919" type="standard" depart="2539.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3920" type="standard" depart="2539.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3921" type="standard" depart="2539.87" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3922" type="standard" depart="2539.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3923" type="standard" depart="2540.27" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3924" type="standard" depart="2540.61" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3925" type="standard" depart="2540.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_3926" type="standard" depart="2541.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3927" type="standard" depart="2541.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3928" type="standard" depart="2541.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_3929" type="standard" depart="2545.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3930" type="standard" depart="2547.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3931" type="standard" depart="2548.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3932" type="standard" depart="2549.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3933" type="standard" depart="2549.11" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3934" type="standard" depart="2549.13" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3935" type="standard" depart="2550.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3936" type="standard" depart="2551.00" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3937" type="standard" depart="2552.86" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3938" type="standard" depart="2553.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_3939" type="standard" depart="2554.07" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3940" type="standard" depart="2554.07" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3941" type="standard" depart="2556.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3942" type="standard" depart="2556.71" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_3943" type="standard" depart="2557.17" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3944" type="standard" depart="2558.16" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_3945" type="standard" depart="2561.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3946" type="standard" depart="2561.11" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_3947" type="standard" depart="2562.58" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_3948" type="standard" depart="2565.31" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3949" type="standard" depart="2568.32" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_3950" type="standard" depart="2569.65" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3951" type="standard" depart="2572.22" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_3952" type="standard" depart="2574.50" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3953" type="standard" depart="2574.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_3954" type="standard" depart="2574.70" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_3955" type="standard" depart="2575.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3956" type="standard" depart="2575.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3957" type="standard" depart="2575.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_3958" type="standard" depart="2576.83" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3959" type="standard" depart="2576.89" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_3960" type="standard" depart="2577.10" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3961" type="standard" depart="2577.10" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3962" type="standard" depart="2578.66" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3963" type="standard" depart="2578.82" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3964" type="standard" depart="2580.09" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3965" type="standard" depart="2581.11" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3966" type="standard" depart="2581.19" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_3967" type="standard" depart="2582.01" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3968" type="standard" depart="2583.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_3969" type="standard" depart="2584.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3970" type="standard" depart="2585.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3971" type="standard" depart="2585.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_3972" type="standard" depart="2585.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3973" type="standard" depart="2587.98" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_3974" type="standard" depart="2588.24" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_3975" type="standard" depart="2589.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3976" type="standard" depart="2589.22" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_3977" type="standard" depart="2590.86" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3978" type="standard" depart="2590.86" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3979" type="standard" depart="2591.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_3980" type="standard" depart="2591.39" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_3981" type="standard" depart="2591.56" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_3982" type="standard" depart="2591.70" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_3983" type="standard" depart="2593.64" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_3984" type="standard" depart="2593.69" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_3985" type="standard" depart="2593.72" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3986" type="standard" depart="2594.00" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_3987" type="standard" depart="2594.05" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_3988" type="standard" depart="2594.88" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3989" type="standard" depart="2595.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_3990" type="standard" depart="2595.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3991" type="standard" depart="2596.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_3992" type="standard" depart="2597.52" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3993" type="standard" depart="2597.66" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3994" type="standard" depart="2598.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_3995" type="standard" depart="2598.23" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_3996" type="standard" depart="2598.58" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3997" type="standard" depart="2601.07" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_3998" type="standard" depart="2601.34" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_3999" type="standard" depart="2602.05" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4000" type="standard" depart="2602.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4001" type="standard" depart="2603.00" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4002" type="standard" depart="2603.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4003" type="standard" depart="2606.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4004" type="standard" depart="2606.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4005" type="standard" depart="2606.82" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4006" type="standard" depart="2606.86" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4007" type="standard" depart="2607.07" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4008" type="standard" depart="2607.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4009" type="standard" depart="2608.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4010" type="standard" depart="2608.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4011" type="standard" depart="2608.40" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4012" type="standard" depart="2609.18" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4013" type="standard" depart="2609.81" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4014" type="standard" depart="2610.38" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4015" type="standard" depart="2611.22" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4016" type="standard" depart="2611.30" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4017" type="standard" depart="2612.88" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4018" type="standard" depart="2613.13" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4019" type="standard" depart="2615.61" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4020" type="standard" depart="2616.09" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4021" type="standard" depart="2616.10" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4022" type="standard" depart="2617.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4023" type="standard" depart="2617.03" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4024" type="standard" depart="2617.51" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4025" type="standard" depart="2617.85" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4026" type="standard" depart="2619.09" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4027" type="standard" depart="2619.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4028" type="standard" depart="2620.82" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4029" type="standard" depart="2621.69" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4030" type="standard" depart="2621.79" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4031" type="standard" depart="2623.31" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4032" type="standard" depart="2623.33" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4033" type="standard" depart="2623.41" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4034" type="standard" depart="2624.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4035" type="standard" depart="2625.39" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4036" type="standard" depart="2626.36" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4037" type="standard" depart="2627.60" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4038" type="standard" depart="2627.73" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4039" type="standard" depart="2628.39" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4040" type="standard" depart="2630.43" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4041" type="standard" depart="2630.44" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_4042" type="standard" depart="2631.16" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4043" type="standard" depart="2631.17" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4044" type="standard" depart="2631.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4045" type="standard" depart="2631.66" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4046" type="standard" depart="2631.95" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4047" type="standard" depart="2632.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4048" type="standard" depart="2633.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4049" type="standard" depart="2633.60" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4050" type="standard" depart="2634.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4051" type="standard" depart="2637.99" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_4052" type="standard" depart="2638.17" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4053" type="standard" depart="2638.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4054" type="standard" depart="2638.64" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4055" type="standard" depart="2639.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4056" type="standard" depart="2639.54" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_4057" type="standard" depart="2639.93" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4058" type="standard" depart="2643.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4059" type="standard" depart="2643.63" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4060" type="standard" depart="2643.81" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4061" type="standard" depart="2644.38" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4062" type="standard" depart="2645.53" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4063" type="standard" depart="2645.84" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4064" type="standard" depart="2645.84" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4065" type="standard" depart="2645.84" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4066" type="standard" depart="2646.02" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_4067" type="standard" depart="2646.12" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4068" type="standard" depart="2646.20" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4069" type="standard" depart="2647.04" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4070" type="standard" depart="2647.80" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4071" type="standard" depart="2648.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4072" type="standard" depart="2649.19" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_4073" type="standard" depart="2649.37" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4074" type="standard" depart="2649.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4075" type="standard" depart="2650.76" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4076" type="standard" depart="2650.76" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4077" type="standard" depart="2650.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4078" type="standard" depart="2651.85" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4079" type="standard" depart="2652.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4080" type="standard" depart="2652.88" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4081" type="standard" depart="2652.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4082" type="standard" depart="2653.30" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4083" type="standard" depart="2653.30" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4084" type="standard" depart="2653.67" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4085" type="standard" depart="2653.77" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4086" type="standard" depart="2653.80" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_4087" type="standard" depart="2654.20" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_4088" type="standard" depart="2654.25" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4089" type="standard" depart="2655.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4090" type="standard" depart="2655.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4091" type="standard" depart="2655.98" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4092" type="standard" depart="2656.04" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4093" type="standard" depart="2658.59" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4094" type="standard" depart="2660.83" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4095" type="standard" depart="2662.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4096" type="standard" depart="2663.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4097" type="standard" depart="2665.22" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4098" type="standard" depart="2665.23" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4099" type="standard" depart="2666.15" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4100" type="standard" depart="2666.89" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4101" type="standard" depart="2667.27" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4102" type="standard" depart="2667.69" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4103" type="standard" depart="2668.30" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_4104" type="standard" depart="2669.37" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4105" type="standard" depart="2669.47" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4106" type="standard" depart="2669.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4107" type="standard" depart="2669.73" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4108" type="standard" depart="2670.16" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4109" type="standard" depart="2670.35" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4110" type="standard" depart="2671.21" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4111" type="standard" depart="2671.93" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4112" type="standard" depart="2672.03" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_4113" type="standard" depart="2673.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4114" type="standard" depart="2674.03" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4115" type="standard" depart="2674.04" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4116" type="standard" depart="2677.13" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4117" type="standard" depart="2677.18" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4118" type="standard" depart="2679.13" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4119" type="standard" depart="2679.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4120" type="standard" depart="2679.56" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4121" type="standard" depart="2679.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4122" type="standard" depart="2679.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4123" type="standard" depart="2679.93" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4124" type="standard" depart="2680.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4125" type="standard" depart="2680.61" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4126" type="standard" depart="2680.98" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4127" type="standard" depart="2681.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4128" type="standard" depart="2681.20" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4129" type="standard" depart="2681.20" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4130" type="standard" depart="2681.22" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4131" type="standard" depart="2681.78" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4132" type="standard" depart="2681.79" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4133" type="standard" depart="2682.14" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4134" type="standard" depart="2682.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4135" type="standard" depart="2682.74" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4136" type="standard" depart="2683.16" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4137" type="standard" depart="2683.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4138" type="standard" depart="2683.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4139" type="standard" depart="2683.70" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4140" type="standard" depart="2685.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4141" type="standard" depart="2685.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4142" type="standard" depart="2685.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4143" type="standard" depart="2686.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4144" type="standard" depart="2686.89" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4145" type="standard" depart="2686.89" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4146" type="standard" depart="2687.28" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4147" type="standard" depart="2687.30" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4148" type="standard" depart="2687.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4149" type="standard" depart="2688.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4150" type="standard" depart="2689.12" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4151" type="standard" depart="2689.38" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4152" type="standard" depart="2690.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4153" type="standard" depart="2690.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4154" type="standard" depart="2690.83" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4155" type="standard" depart="2691.15" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4156" type="standard" depart="2691.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4157" type="standard" depart="2691.38" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4158" type="standard" depart="2691.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4159" type="standard" depart="2692.45" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4160" type="standard" depart="2692.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4161" type="standard" depart="2694.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4162" type="standard" depart="2695.74" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_4163" type="standard" depart="2695.93" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4164" type="standard" depart="2696.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4165" type="standard" depart="2697.82" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4166" type="standard" depart="2698.55" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4167" type="standard" depart="2698.56" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4168" type="standard" depart="2698.65" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4169" type="standard" depart="2699.16" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_4170" type="standard" depart="2699.28" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4171" type="standard" depart="2699.34" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4172" type="standard" depart="2699.55" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4173" type="standard" depart="2699.63" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4174" type="standard" depart="2699.64" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4175" type="standard" depart="2699.69" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4176" type="standard" depart="2699.96" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4177" type="standard" depart="2700.00" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4178" type="standard" depart="2700.00" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4179" type="standard" depart="2700.07" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4180" type="standard" depart="2700.10" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4181" type="standard" depart="2700.36" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4182" type="standard" depart="2700.61" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4183" type="standard" depart="2700.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4184" type="standard" depart="2701.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4185" type="standard" depart="2701.27" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4186" type="standard" depart="2702.64" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4187" type="standard" depart="2703.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4188" type="standard" depart="2703.91" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4189" type="standard" depart="2704.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4190" type="standard" depart="2705.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4191" type="standard" depart="2706.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4192" type="standard" depart="2707.35" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4193" type="standard" depart="2708.08" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4194" type="standard" depart="2708.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4195" type="standard" depart="2709.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4196" type="standard" depart="2709.80" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4197" type="standard" depart="2711.72" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4198" type="standard" depart="2711.87" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4199" type="standard" depart="2713.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4200" type="standard" depart="2713.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4201" type="standard" depart="2713.77" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4202" type="standard" depart="2714.12" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4203" type="standard" depart="2714.23" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4204" type="standard" depart="2714.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4205" type="standard" depart="2715.48" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4206" type="standard" depart="2715.69" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4207" type="standard" depart="2715.76" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4208" type="standard" depart="2716.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4209" type="standard" depart="2717.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4210" type="standard" depart="2717.01" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4211" type="standard" depart="2719.00" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4212" type="standard" depart="2722.08" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4213" type="standard" depart="2722.09" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4214" type="standard" depart="2722.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4215" type="standard" depart="2722.30" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4216" type="standard" depart="2722.60" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4217" type="standard" depart="2723.52" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4218" type="standard" depart="2723.85" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4219" type="standard" depart="2725.35" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4220" type="standard" depart="2725.36" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4221" type="standard" depart="2728.19" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4222" type="standard" depart="2730.27" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_4223" type="standard" depart="2733.93" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4224" type="standard" depart="2736.08" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4225" type="standard" depart="2736.09" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4226" type="standard" depart="2736.12" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4227" type="standard" depart="2736.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4228" type="standard" depart="2741.64" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4229" type="standard" depart="2743.71" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4230" type="standard" depart="2745.67" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4231" type="standard" depart="2746.58" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4232" type="standard" depart="2748.35" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4233" type="standard" depart="2748.86" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4234" type="standard" depart="2753.17" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4235" type="standard" depart="2753.24" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4236" type="standard" depart="2755.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4237" type="standard" depart="2755.89" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4238" type="standard" depart="2755.90" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4239" type="standard" depart="2756.13" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4240" type="standard" depart="2756.83" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4241" type="standard" depart="2759.25" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4242" type="standard" depart="2759.68" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4243" type="standard" depart="2760.39" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4244" type="standard" depart="2762.91" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4245" type="standard" depart="2763.41" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4246" type="standard" depart="2763.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_4247" type="standard" depart="2765.65" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4248" type="standard" depart="2766.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4249" type="standard" depart="2766.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4250" type="standard" depart="2767.14" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4251" type="standard" depart="2773.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4252" type="standard" depart="2775.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4253" type="standard" depart="2775.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4254" type="standard" depart="2775.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4255" type="standard" depart="2780.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4256" type="standard" depart="2780.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4257" type="standard" depart="2781.78" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_4258" type="standard" depart="2782.12" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4259" type="standard" depart="2782.56" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4260" type="standard" depart="2782.57" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4261" type="standard" depart="2784.36" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4262" type="standard" depart="2785.04" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4263" type="standard" depart="2785.24" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4264" type="standard" depart="2785.26" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_4265" type="standard" depart="2786.54" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4266" type="standard" depart="2787.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4267" type="standard" depart="2787.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4268" type="standard" depart="2787.97" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4269" type="standard" depart="2788.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4270" type="standard" depart="2788.79" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4271" type="standard" depart="2789.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4272" type="standard" depart="2790.17" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4273" type="standard" depart="2790.38" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4274" type="standard" depart="2791.12" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4275" type="standard" depart="2791.69" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4276" type="standard" depart="2791.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4277" type="standard" depart="2792.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4278" type="standard" depart="2793.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4279" type="standard" depart="2793.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4280" type="standard" depart="2795.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4281" type="standard" depart="2795.65" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4282" type="standard" depart="2796.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4283" type="standard" depart="2798.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4284" type="standard" depart="2798.75" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4285" type="standard" depart="2800.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4286" type="standard" depart="2800.49" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4287" type="standard" depart="2801.42" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4288" type="standard" depart="2801.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4289" type="standard" depart="2804.63" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4290" type="standard" depart="2804.95" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4291" type="standard" depart="2808.32" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4292" type="standard" depart="2809.00" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4293" type="standard" depart="2809.55" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4294" type="standard" depart="2809.85" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4295" type="standard" depart="2809.86" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4296" type="standard" depart="2809.86" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4297" type="standard" depart="2810.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4298" type="standard" depart="2810.18" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4299" type="standard" depart="2810.18" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4300" type="standard" depart="2810.48" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4301" type="standard" depart="2810.51" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4302" type="standard" depart="2810.92" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_4303" type="standard" depart="2812.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4304" type="standard" depart="2814.27" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4305" type="standard" depart="2814.51" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4306" type="standard" depart="2816.03" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4307" type="standard" depart="2817.64" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4308" type="standard" depart="2818.24" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4309" type="standard" depart="2818.24" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4310" type="standard" depart="2823.88" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4311" type="standard" depart="2824.70" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4312" type="standard" depart="2826.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4313" type="standard" depart="2827.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4314" type="standard" depart="2827.08" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4315" type="standard" depart="2827.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4316" type="standard" depart="2828.28" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4317" type="standard" depart="2828.70" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4318" type="standard" depart="2828.74" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4319" type="standard" depart="2828.93" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4320" type="standard" depart="2830.15" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4321" type="standard" depart="2831.86" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4322" type="standard" depart="2832.89" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_4323" type="standard" depart="2832.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4324" type="standard" depart="2835.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4325" type="standard" depart="2835.78" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4326" type="standard" depart="2836.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4327" type="standard" depart="2837.02" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4328" type="standard" depart="2837.33" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4329" type="standard" depart="2838.58" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4330" type="standard" depart="2838.65" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4331" type="standard" depart="2840.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4332" type="standard" depart="2840.64" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4333" type="standard" depart="2841.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4334" type="standard" depart="2841.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4335" type="standard" depart="2842.04" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4336" type="standard" depart="2842.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4337" type="standard" depart="2842.29" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4338" type="standard" depart="2842.30" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4339" type="standard" depart="2845.48" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4340" type="standard" depart="2846.24" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_4341" type="standard" depart="2846.25" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4342" type="standard" depart="2846.86" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4343" type="standard" depart="2848.84" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4344" type="standard" depart="2849.20" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4345" type="standard" depart="2849.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4346" type="standard" depart="2849.64" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4347" type="standard" depart="2849.69" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4348" type="standard" depart="2851.19" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4349" type="standard" depart="2851.19" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_4350" type="standard" depart="2852.75" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4351" type="standard" depart="2853.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4352" type="standard" depart="2853.47" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4353" type="standard" depart="2855.39" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_4354" type="standard" depart="2856.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4355" type="standard" depart="2856.62" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4356" type="standard" depart="2856.87" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4357" type="standard" depart="2857.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4358" type="standard" depart="2857.04" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4359" type="standard" depart="2857.18" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4360" type="standard" depart="2857.32" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4361" type="standard" depart="2861.60" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4362" type="standard" depart="2861.78" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4363" type="standard" depart="2865.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4364" type="standard" depart="2865.63" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4365" type="standard" depart="2866.78" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4366" type="standard" depart="2867.15" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4367" type="standard" depart="2868.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4368" type="standard" depart="2868.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4369" type="standard" depart="2868.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4370" type="standard" depart="2868.46" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4371" type="standard" depart="2872.59" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4372" type="standard" depart="2872.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4373" type="standard" depart="2873.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4374" type="standard" depart="2873.35" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4375" type="standard" depart="2875.46" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4376" type="standard" depart="2877.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4377" type="standard" depart="2877.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4378" type="standard" depart="2878.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4379" type="standard" depart="2879.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4380" type="standard" depart="2879.86" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4381" type="standard" depart="2880.97" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4382" type="standard" depart="2880.97" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4383" type="standard" depart="2882.02" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4384" type="standard" depart="2882.57" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4385" type="standard" depart="2883.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4386" type="standard" depart="2883.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4387" type="standard" depart="2885.22" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4388" type="standard" depart="2886.75" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4389" type="standard" depart="2888.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4390" type="standard" depart="2890.88" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4391" type="standard" depart="2891.71" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4392" type="standard" depart="2893.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4393" type="standard" depart="2894.21" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4394" type="standard" depart="2894.28" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4395" type="standard" depart="2895.01" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4396" type="standard" depart="2895.04" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4397" type="standard" depart="2895.54" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4398" type="standard" depart="2898.88" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4399" type="standard" depart="2900.16" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4400" type="standard" depart="2900.20" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4401" type="standard" depart="2900.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4402" type="standard" depart="2900.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4403" type="standard" depart="2902.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4404" type="standard" depart="2902.13" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4405" type="standard" depart="2902.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4406" type="standard" depart="2902.99" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_4407" type="standard" depart="2903.77" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4408" type="standard" depart="2904.14" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4409" type="standard" depart="2904.90" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4410" type="standard" depart="2905.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4411" type="standard" depart="2905.34" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4412" type="standard" depart="2905.53" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4413" type="standard" depart="2905.59" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4414" type="standard" depart="2906.58" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4415" type="standard" depart="2907.42" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_4416" type="standard" depart="2907.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4417" type="standard" depart="2908.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4418" type="standard" depart="2910.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4419" type="standard" depart="2911.08" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4420" type="standard" depart="2911.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4421" type="standard" depart="2912.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4422" type="standard" depart="2912.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4423" type="standard" depart="2912.85" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4424" type="standard" depart="2915.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4425" type="standard" depart="2915.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4426" type="standard" depart="2915.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4427" type="standard" depart="2915.98" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_4428" type="standard" depart="2918.90" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4429" type="standard" depart="2919.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4430" type="standard" depart="2919.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4431" type="standard" depart="2919.80" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4432" type="standard" depart="2920.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4433" type="standard" depart="2922.08" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4434" type="standard" depart="2922.09" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4435" type="standard" depart="2922.66" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4436" type="standard" depart="2922.66" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4437" type="standard" depart="2925.83" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4438" type="standard" depart="2926.43" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4439" type="standard" depart="2926.68" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4440" type="standard" depart="2926.90" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4441" type="standard" depart="2927.04" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4442" type="standard" depart="2928.51" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4443" type="standard" depart="2930.91" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4444" type="standard" depart="2931.05" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4445" type="standard" depart="2931.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4446" type="standard" depart="2932.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4447" type="standard" depart="2932.88" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4448" type="standard" depart="2933.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4449" type="standard" depart="2934.27" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4450" type="standard" depart="2934.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4451" type="standard" depart="2934.66" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4452" type="standard" depart="2934.73" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4453" type="standard" depart="2934.87" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4454" type="standard" depart="2936.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4455" type="standard" depart="2936.61" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_4456" type="standard" depart="2937.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4457" type="standard" depart="2937.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4458" type="standard" depart="2937.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4459" type="standard" depart="2937.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4460" type="standard" depart="2938.62" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4461" type="standard" depart="2938.62" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4462" type="standard" depart="2939.27" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_4463" type="standard" depart="2939.58" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4464" type="standard" depart="2939.90" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4465" type="standard" depart="2940.24" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4466" type="standard" depart="2941.41" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4467" type="standard" depart="2941.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4468" type="standard" depart="2941.92" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4469" type="standard" depart="2941.94" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4470" type="standard" depart="2942.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4471" type="standard" depart="2942.40" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4472" type="standard" depart="2942.56" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4473" type="standard" depart="2943.01" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4474" type="standard" depart="2943.04" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4475" type="standard" depart="2943.32" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4476" type="standard" depart="2944.38" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4477" type="standard" depart="2944.41" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4478" type="standard" depart="2945.50" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4479" type="standard" depart="2945.54" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4480" type="standard" depart="2945.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4481" type="standard" depart="2945.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4482" type="standard" depart="2945.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4483" type="standard" depart="2946.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4484" type="standard" depart="2946.62" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4485" type="standard" depart="2946.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4486" type="standard" depart="2947.58" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4487" type="standard" depart="2947.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4488" type="standard" depart="2948.35" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4489" type="standard" depart="2949.55" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4490" type="standard" depart="2950.93" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4491" type="standard" depart="2952.44" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4492" type="standard" depart="2952.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_4493" type="standard" depart="2953.01" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4494" type="standard" depart="2953.01" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4495" type="standard" depart="2953.02" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4496" type="standard" depart="2953.58" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4497" type="standard" depart="2953.74" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4498" type="standard" depart="2953.75" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4499" type="standard" depart="2954.44" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4500" type="standard" depart="2954.59" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4501" type="standard" depart="2955.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4502" type="standard" depart="2957.11" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4503" type="standard" depart="2958.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4504" type="standard" depart="2959.34" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4505" type="standard" depart="2959.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4506" type="standard" depart="2959.90" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4507" type="standard" depart="2960.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4508" type="standard" depart="2960.34" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4509" type="standard" depart="2960.35" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4510" type="standard" depart="2960.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4511" type="standard" depart="2961.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4512" type="standard" depart="2962.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4513" type="standard" depart="2962.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4514" type="standard" depart="2963.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4515" type="standard" depart="2963.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4516" type="standard" depart="2964.03" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4517" type="standard" depart="2964.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4518" type="standard" depart="2964.53" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4519" type="standard" depart="2966.97" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_4520" type="standard" depart="2967.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4521" type="standard" depart="2967.60" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4522" type="standard" depart="2969.99" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4523" type="standard" depart="2975.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4524" type="standard" depart="2976.34" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4525" type="standard" depart="2976.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4526" type="standard" depart="2978.24" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4527" type="standard" depart="2980.91" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4528" type="standard" depart="2980.94" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4529" type="standard" depart="2983.16" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4530" type="standard" depart="2983.34" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4531" type="standard" depart="2983.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4532" type="standard" depart="2984.03" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_4533" type="standard" depart="2984.04" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4534" type="standard" depart="2984.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4535" type="standard" depart="2984.54" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4536" type="standard" depart="2984.73" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4537" type="standard" depart="2984.97" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4538" type="standard" depart="2985.29" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4539" type="standard" depart="2985.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4540" type="standard" depart="2985.88" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4541" type="standard" depart="2986.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4542" type="standard" depart="2987.24" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4543" type="standard" depart="2987.24" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4544" type="standard" depart="2987.67" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4545" type="standard" depart="2989.41" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4546" type="standard" depart="2989.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_4547" type="standard" depart="2989.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_4548" type="standard" depart="2990.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4549" type="standard" depart="2990.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4550" type="standard" depart="2990.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4551" type="standard" depart="2990.81" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4552" type="standard" depart="2990.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4553" type="standard" depart="2991.52" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4554" type="standard" depart="2991.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4555" type="standard" depart="2991.85" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4556" type="standard" depart="2992.80" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4557" type="standard" depart="2993.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4558" type="standard" depart="2995.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4559" type="standard" depart="2995.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4560" type="standard" depart="2995.94" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4561" type="standard" depart="2996.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4562" type="standard" depart="2996.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4563" type="standard" depart="2996.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4564" type="standard" depart="2997.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4565" type="standard" depart="2997.53" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4566" type="standard" depart="2997.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4567" type="standard" depart="2997.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4568" type="standard" depart="2997.82" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4569" type="standard" depart="2998.21" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4570" type="standard" depart="2998.71" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_4571" type="standard" depart="2998.78" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4572" type="standard" depart="2998.82" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4573" type="standard" depart="2998.94" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4574" type="standard" depart="2999.44" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4575" type="standard" depart="2999.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4576" type="standard" depart="2999.92" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4577" type="standard" depart="2999.96" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4578" type="standard" depart="3000.00" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4579" type="standard" depart="3000.00" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4580" type="standard" depart="3000.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4581" type="standard" depart="3000.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4582" type="standard" depart="3000.09" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4583" type="standard" depart="3000.13" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4584" type="standard" depart="3000.34" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4585" type="standard" depart="3000.40" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4586" type="standard" depart="3000.89" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4587" type="standard" depart="3001.26" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4588" type="standard" depart="3001.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4589" type="standard" depart="3004.32" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4590" type="standard" depart="3004.44" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4591" type="standard" depart="3006.61" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4592" type="standard" depart="3006.97" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4593" type="standard" depart="3008.91" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4594" type="standard" depart="3008.91" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4595" type="standard" depart="3009.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4596" type="standard" depart="3010.44" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4597" type="standard" depart="3010.44" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4598" type="standard" depart="3010.78" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4599" type="standard" depart="3011.79" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4600" type="standard" depart="3012.12" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4601" type="standard" depart="3013.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4602" type="standard" depart="3013.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4603" type="standard" depart="3014.14" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4604" type="standard" depart="3017.53" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4605" type="standard" depart="3017.55" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4606" type="standard" depart="3017.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4607" type="standard" depart="3018.82" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_4608" type="standard" depart="3020.24" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_4609" type="standard" depart="3020.87" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4610" type="standard" depart="3021.62" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4611" type="standard" depart="3024.54" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4612" type="standard" depart="3026.89" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4613" type="standard" depart="3026.91" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_4614" type="standard" depart="3027.81" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4615" type="standard" depart="3028.43" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4616" type="standard" depart="3030.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4617" type="standard" depart="3030.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4618" type="standard" depart="3030.56" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4619" type="standard" depart="3030.66" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4620" type="standard" depart="3031.46" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4621" type="standard" depart="3032.06" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4622" type="standard" depart="3032.54" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4623" type="standard" depart="3033.87" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4624" type="standard" depart="3034.46" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4625" type="standard" depart="3034.83" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4626" type="standard" depart="3036.52" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4627" type="standard" depart="3036.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4628" type="standard" depart="3037.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4629" type="standard" depart="3039.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4630" type="standard" depart="3040.48" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4631" type="standard" depart="3040.53" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4632" type="standard" depart="3042.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4633" type="standard" depart="3043.15" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4634" type="standard" depart="3044.10" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4635" type="standard" depart="3046.19" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4636" type="standard" depart="3049.13" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4637" type="standard" depart="3050.80" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4638" type="standard" depart="3051.50" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4639" type="standard" depart="3052.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4640" type="standard" depart="3053.63" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4641" type="standard" depart="3054.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4642" type="standard" depart="3054.78" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4643" type="standard" depart="3056.09" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4644" type="standard" depart="3057.10" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4645" type="standard" depart="3057.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4646" type="standard" depart="3062.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4647" type="standard" depart="3062.96" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4648" type="standard" depart="3063.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4649" type="standard" depart="3063.54" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4650" type="standard" depart="3063.62" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4651" type="standard" depart="3065.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4652" type="standard" depart="3066.14" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4653" type="standard" depart="3068.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4654" type="standard" depart="3070.75" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4655" type="standard" depart="3072.16" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4656" type="standard" depart="3074.27" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4657" type="standard" depart="3075.06" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4658" type="standard" depart="3075.18" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4659" type="standard" depart="3075.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4660" type="standard" depart="3076.47" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4661" type="standard" depart="3076.72" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4662" type="standard" depart="3077.46" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4663" type="standard" depart="3078.14" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4664" type="standard" depart="3079.79" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4665" type="standard" depart="3080.11" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4666" type="standard" depart="3080.72" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4667" type="standard" depart="3081.09" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4668" type="standard" depart="3081.09" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4669" type="standard" depart="3081.10" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4670" type="standard" depart="3081.13" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4671" type="standard" depart="3081.34" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4672" type="standard" depart="3081.41" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4673" type="standard" depart="3081.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4674" type="standard" depart="3081.67" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4675" type="standard" depart="3081.77" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4676" type="standard" depart="3083.35" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4677" type="standard" depart="3083.44" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4678" type="standard" depart="3083.96" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4679" type="standard" depart="3084.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4680" type="standard" depart="3085.40" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4681" type="standard" depart="3085.76" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4682" type="standard" depart="3085.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4683" type="standard" depart="3087.85" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4684" type="standard" depart="3087.97" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_4685" type="standard" depart="3088.00" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4686" type="standard" depart="3088.64" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_4687" type="standard" depart="3090.59" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4688" type="standard" depart="3090.77" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4689" type="standard" depart="3093.61" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4690" type="standard" depart="3094.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4691" type="standard" depart="3095.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4692" type="standard" depart="3097.77" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4693" type="standard" depart="3100.38" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4694" type="standard" depart="3103.31" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4695" type="standard" depart="3103.83" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4696" type="standard" depart="3104.65" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4697" type="standard" depart="3105.78" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4698" type="standard" depart="3105.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4699" type="standard" depart="3105.89" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4700" type="standard" depart="3106.05" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4701" type="standard" depart="3106.22" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4702" type="standard" depart="3106.22" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4703" type="standard" depart="3106.58" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4704" type="standard" depart="3106.59" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4705" type="standard" depart="3107.06" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4706" type="standard" depart="3107.20" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4707" type="standard" depart="3107.52" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_4708" type="standard" depart="3107.61" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4709" type="standard" depart="3107.70" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4710" type="standard" depart="3107.85" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4711" type="standard" depart="3108.10" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4712" type="standard" depart="3108.46" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4713" type="standard" depart="3109.26" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4714" type="standard" depart="3109.27" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4715" type="standard" depart="3109.58" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4716" type="standard" depart="3110.61" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_4717" type="standard" depart="3110.64" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_4718" type="standard" depart="3110.85" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4719" type="standard" depart="3110.91" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4720" type="standard" depart="3110.94" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4721" type="standard" depart="3111.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4722" type="standard" depart="3112.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4723" type="standard" depart="3112.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4724" type="standard" depart="3113.07" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4725" type="standard" depart="3113.24" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4726" type="standard" depart="3114.05" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4727" type="standard" depart="3114.09" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4728" type="standard" depart="3114.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4729" type="standard" depart="3115.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4730" type="standard" depart="3115.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4731" type="standard" depart="3117.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4732" type="standard" depart="3117.91" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4733" type="standard" depart="3118.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4734" type="standard" depart="3118.14" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4735" type="standard" depart="3118.20" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4736" type="standard" depart="3118.54" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4737" type="standard" depart="3118.58" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4738" type="standard" depart="3120.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4739" type="standard" depart="3120.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4740" type="standard" depart="3120.93" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4741" type="standard" depart="3121.73" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4742" type="standard" depart="3121.80" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4743" type="standard" depart="3122.40" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4744" type="standard" depart="3123.29" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4745" type="standard" depart="3123.32" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_4746" type="standard" depart="3123.43" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4747" type="standard" depart="3123.59" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4748" type="standard" depart="3123.81" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4749" type="standard" depart="3124.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4750" type="standard" depart="3124.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4751" type="standard" depart="3125.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4752" type="standard" depart="3125.85" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_4753" type="standard" depart="3125.85" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4754" type="standard" depart="3125.87" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4755" type="standard" depart="3128.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4756" type="standard" depart="3129.64" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4757" type="standard" depart="3131.39" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4758" type="standard" depart="3132.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4759" type="standard" depart="3132.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4760" type="standard" depart="3132.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4761" type="standard" depart="3133.50" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4762" type="standard" depart="3133.56" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4763" type="standard" depart="3136.27" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4764" type="standard" depart="3136.29" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4765" type="standard" depart="3136.76" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_4766" type="standard" depart="3137.15" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4767" type="standard" depart="3137.61" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4768" type="standard" depart="3137.94" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4769" type="standard" depart="3138.65" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4770" type="standard" depart="3138.65" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4771" type="standard" depart="3140.59" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_4772" type="standard" depart="3141.23" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4773" type="standard" depart="3141.33" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4774" type="standard" depart="3144.94" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4775" type="standard" depart="3145.59" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4776" type="standard" depart="3145.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4777" type="standard" depart="3145.60" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4778" type="standard" depart="3145.98" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4779" type="standard" depart="3147.14" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4780" type="standard" depart="3147.18" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4781" type="standard" depart="3147.64" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4782" type="standard" depart="3147.77" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_4783" type="standard" depart="3147.77" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4784" type="standard" depart="3147.95" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4785" type="standard" depart="3150.28" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4786" type="standard" depart="3152.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4787" type="standard" depart="3152.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4788" type="standard" depart="3153.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4789" type="standard" depart="3153.37" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4790" type="standard" depart="3153.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4791" type="standard" depart="3154.87" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4792" type="standard" depart="3155.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4793" type="standard" depart="3155.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4794" type="standard" depart="3156.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4795" type="standard" depart="3156.35" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_4796" type="standard" depart="3158.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4797" type="standard" depart="3158.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4798" type="standard" depart="3159.07" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4799" type="standard" depart="3160.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4800" type="standard" depart="3160.47" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4801" type="standard" depart="3161.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4802" type="standard" depart="3161.55" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4803" type="standard" depart="3161.68" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4804" type="standard" depart="3163.03" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4805" type="standard" depart="3163.60" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4806" type="standard" depart="3163.68" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4807" type="standard" depart="3163.99" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4808" type="standard" depart="3164.86" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4809" type="standard" depart="3170.71" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4810" type="standard" depart="3171.61" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4811" type="standard" depart="3171.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4812" type="standard" depart="3173.18" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4813" type="standard" depart="3174.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4814" type="standard" depart="3174.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4815" type="standard" depart="3174.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4816" type="standard" depart="3180.52" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4817" type="standard" depart="3180.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4818" type="standard" depart="3182.14" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4819" type="standard" depart="3182.15" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4820" type="standard" depart="3184.10" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4821" type="standard" depart="3184.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4822" type="standard" depart="3184.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4823" type="standard" depart="3184.78" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4824" type="standard" depart="3185.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4825" type="standard" depart="3185.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4826" type="standard" depart="3185.45" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4827" type="standard" depart="3185.46" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4828" type="standard" depart="3185.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4829" type="standard" depart="3185.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4830" type="standard" depart="3186.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4831" type="standard" depart="3186.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4832" type="standard" depart="3186.47" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4833" type="standard" depart="3186.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4834" type="standard" depart="3186.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4835" type="standard" depart="3186.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4836" type="standard" depart="3186.91" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4837" type="standard" depart="3187.09" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4838" type="standard" depart="3187.56" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4839" type="standard" depart="3187.70" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4840" type="standard" depart="3187.74" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4841" type="standard" depart="3188.59" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4842" type="standard" depart="3188.76" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4843" type="standard" depart="3189.47" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4844" type="standard" depart="3191.47" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4845" type="standard" depart="3191.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4846" type="standard" depart="3192.46" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4847" type="standard" depart="3192.80" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4848" type="standard" depart="3193.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4849" type="standard" depart="3193.57" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4850" type="standard" depart="3194.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4851" type="standard" depart="3194.42" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4852" type="standard" depart="3195.71" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4853" type="standard" depart="3196.52" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4854" type="standard" depart="3199.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4855" type="standard" depart="3200.17" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4856" type="standard" depart="3200.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4857" type="standard" depart="3202.78" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4858" type="standard" depart="3202.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4859" type="standard" depart="3203.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4860" type="standard" depart="3204.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4861" type="standard" depart="3205.22" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_4862" type="standard" depart="3205.28" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4863" type="standard" depart="3205.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4864" type="standard" depart="3206.57" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4865" type="standard" depart="3206.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4866" type="standard" depart="3207.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4867" type="standard" depart="3207.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4868" type="standard" depart="3207.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4869" type="standard" depart="3207.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4870" type="standard" depart="3207.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4871" type="standard" depart="3207.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4872" type="standard" depart="3208.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4873" type="standard" depart="3208.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4874" type="standard" depart="3208.58" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4875" type="standard" depart="3210.01" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4876" type="standard" depart="3210.48" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4877" type="standard" depart="3210.57" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4878" type="standard" depart="3210.93" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4879" type="standard" depart="3211.04" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4880" type="standard" depart="3211.52" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4881" type="standard" depart="3212.05" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4882" type="standard" depart="3212.70" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4883" type="standard" depart="3213.60" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4884" type="standard" depart="3215.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4885" type="standard" depart="3215.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4886" type="standard" depart="3215.90" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4887" type="standard" depart="3215.91" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4888" type="standard" depart="3215.94" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4889" type="standard" depart="3216.18" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4890" type="standard" depart="3216.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4891" type="standard" depart="3216.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4892" type="standard" depart="3218.45" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4893" type="standard" depart="3219.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4894" type="standard" depart="3220.19" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4895" type="standard" depart="3220.98" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_4896" type="standard" depart="3221.44" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4897" type="standard" depart="3223.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4898" type="standard" depart="3223.59" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4899" type="standard" depart="3223.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4900" type="standard" depart="3224.33" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4901" type="standard" depart="3225.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4902" type="standard" depart="3226.62" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4903" type="standard" depart="3226.82" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4904" type="standard" depart="3226.97" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4905" type="standard" depart="3228.46" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4906" type="standard" depart="3228.47" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4907" type="standard" depart="3228.60" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4908" type="standard" depart="3229.12" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4909" type="standard" depart="3229.44" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_4910" type="standard" depart="3231.53" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4911" type="standard" depart="3232.62" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_4912" type="standard" depart="3233.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4913" type="standard" depart="3236.78" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4914" type="standard" depart="3236.81" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4915" type="standard" depart="3237.35" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4916" type="standard" depart="3237.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4917" type="standard" depart="3237.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4918" type="standard" depart="3237.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4919" type="standard" depart="3237.72" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4920" type="standard" depart="3237.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4921" type="standard" depart="3238.69" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_4922" type="standard" depart="3238.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4923" type="standard" depart="3238.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4924" type="standard" depart="3238.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4925" type="standard" depart="3239.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4926" type="standard" depart="3239.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4927" type="standard" depart="3239.72" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4928" type="standard" depart="3240.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4929" type="standard" depart="3240.53" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4930" type="standard" depart="3240.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4931" type="standard" depart="3240.98" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4932" type="standard" depart="3241.71" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_4933" type="standard" depart="3244.24" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4934" type="standard" depart="3245.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4935" type="standard" depart="3245.74" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_4936" type="standard" depart="3246.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4937" type="standard" depart="3246.56" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_4938" type="standard" depart="3247.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4939" type="standard" depart="3248.26" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_4940" type="standard" depart="3248.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4941" type="standard" depart="3248.50" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4942" type="standard" depart="3249.17" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4943" type="standard" depart="3252.11" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4944" type="standard" depart="3255.13" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_4945" type="standard" depart="3255.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_4946" type="standard" depart="3257.51" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4947" type="standard" depart="3257.71" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4948" type="standard" depart="3258.51" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4949" type="standard" depart="3261.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_4950" type="standard" depart="3262.15" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4951" type="standard" depart="3263.79" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4952" type="standard" depart="3264.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_4953" type="standard" depart="3264.74" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_4954" type="standard" depart="3265.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4955" type="standard" depart="3265.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_4956" type="standard" depart="3265.92" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4957" type="standard" depart="3266.05" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4958" type="standard" depart="3266.60" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4959" type="standard" depart="3267.47" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4960" type="standard" depart="3268.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4961" type="standard" depart="3268.63" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4962" type="standard" depart="3269.00" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4963" type="standard" depart="3269.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4964" type="standard" depart="3269.06" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4965" type="standard" depart="3269.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4966" type="standard" depart="3269.53" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_4967" type="standard" depart="3269.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_4968" type="standard" depart="3272.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_4969" type="standard" depart="3272.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4970" type="standard" depart="3272.42" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4971" type="standard" depart="3273.18" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4972" type="standard" depart="3274.72" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_4973" type="standard" depart="3275.37" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_4974" type="standard" depart="3275.87" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4975" type="standard" depart="3277.25" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_4976" type="standard" depart="3278.25" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4977" type="standard" depart="3278.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_4978" type="standard" depart="3279.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_4979" type="standard" depart="3279.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_4980" type="standard" depart="3279.85" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4981" type="standard" depart="3280.41" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_4982" type="standard" depart="3280.44" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_4983" type="standard" depart="3280.51" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4984" type="standard" depart="3280.64" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4985" type="standard" depart="3283.27" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_4986" type="standard" depart="3283.99" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4987" type="standard" depart="3284.08" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_4988" type="standard" depart="3284.45" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_4989" type="standard" depart="3285.12" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4990" type="standard" depart="3285.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_4991" type="standard" depart="3285.67" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_4992" type="standard" depart="3286.13" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_4993" type="standard" depart="3286.69" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4994" type="standard" depart="3287.25" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_4995" type="standard" depart="3287.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_4996" type="standard" depart="3288.54" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_4997" type="standard" depart="3289.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_4998" type="standard" depart="3289.39" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_4999" type="standard" depart="3289.49" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5000" type="standard" depart="3289.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_5001" type="standard" depart="3289.93" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_5002" type="standard" depart="3290.40" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5003" type="standard" depart="3290.77" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5004" type="standard" depart="3291.32" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_5005" type="standard" depart="3291.50" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5006" type="standard" depart="3291.79" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5007" type="standard" depart="3292.11" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5008" type="standard" depart="3292.13" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5009" type="standard" depart="3292.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5010" type="standard" depart="3293.37" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5011" type="standard" depart="3294.54" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_5012" type="standard" depart="3295.23" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_5013" type="standard" depart="3295.73" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5014" type="standard" depart="3296.17" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_5015" type="standard" depart="3296.61" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5016" type="standard" depart="3296.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_5017" type="standard" depart="3297.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5018" type="standard" depart="3297.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_5019" type="standard" depart="3297.65" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5020" type="standard" depart="3297.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_5021" type="standard" depart="3298.04" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_5022" type="standard" depart="3298.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5023" type="standard" depart="3298.42" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5024" type="standard" depart="3298.55" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_5025" type="standard" depart="3298.61" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5026" type="standard" depart="3298.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_5027" type="standard" depart="3299.98" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5028" type="standard" depart="3300.00" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_5029" type="standard" depart="3300.04" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5030" type="standard" depart="3300.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_5031" type="standard" depart="3300.80" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5032" type="standard" depart="3300.82" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5033" type="standard" depart="3301.01" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5034" type="standard" depart="3301.01" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_5035" type="standard" depart="3301.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5036" type="standard" depart="3302.08" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_5037" type="standard" depart="3303.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5038" type="standard" depart="3303.71" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_5039" type="standard" depart="3303.78" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_5040" type="standard" depart="3303.89" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_5041" type="standard" depart="3304.27" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5042" type="standard" depart="3305.27" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5043" type="standard" depart="3305.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5044" type="standard" depart="3306.01" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5045" type="standard" depart="3306.13" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5046" type="standard" depart="3306.72" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5047" type="standard" depart="3307.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_5048" type="standard" depart="3307.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5049" type="standard" depart="3308.21" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5050" type="standard" depart="3308.88" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_5051" type="standard" depart="3309.36" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5052" type="standard" depart="3309.49" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5053" type="standard" depart="3309.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_5054" type="standard" depart="3309.68" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5055" type="standard" depart="3310.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5056" type="standard" depart="3310.58" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5057" type="standard" depart="3310.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_5058" type="standard" depart="3311.40" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5059" type="standard" depart="3311.79" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_5060" type="standard" depart="3315.47" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5061" type="standard" depart="3316.06" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5062" type="standard" depart="3316.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_5063" type="standard" depart="3321.03" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_5064" type="standard" depart="3321.03" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_5065" type="standard" depart="3321.06" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5066" type="standard" depart="3321.51" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5067" type="standard" depart="3322.04" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5068" type="standard" depart="3323.41" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5069" type="standard" depart="3323.74" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5070" type="standard" depart="3323.90" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5071" type="standard" depart="3325.45" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_5072" type="standard" depart="3326.02" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5073" type="standard" depart="3327.26" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5074" type="standard" depart="3327.28" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_5075" type="standard" depart="3328.03" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_5076" type="standard" depart="3329.40" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5077" type="standard" depart="3329.49" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_5078" type="standard" depart="3329.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_5079" type="standard" depart="3329.67" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5080" type="standard" depart="3330.38" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5081" type="standard" depart="3330.44" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5082" type="standard" depart="3330.54" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5083" type="standard" depart="3331.78" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_5084" type="standard" depart="3332.60" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5085" type="standard" depart="3332.63" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5086" type="standard" depart="3332.82" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_5087" type="standard" depart="3333.29" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_5088" type="standard" depart="3334.31" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5089" type="standard" depart="3336.74" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5090" type="standard" depart="3337.45" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5091" type="standard" depart="3337.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_5092" type="standard" depart="3339.08" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5093" type="standard" depart="3339.12" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5094" type="standard" depart="3339.43" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5095" type="standard" depart="3339.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5096" type="standard" depart="3340.11" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5097" type="standard" depart="3344.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5098" type="standard" depart="3344.70" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_5099" type="standard" depart="3347.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5100" type="standard" depart="3350.29" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5101" type="standard" depart="3353.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5102" type="standard" depart="3353.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5103" type="standard" depart="3353.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5104" type="standard" depart="3356.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5105" type="standard" depart="3356.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5106" type="standard" depart="3356.37" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_5107" type="standard" depart="3359.49" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5108" type="standard" depart="3360.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_5109" type="standard" depart="3360.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_5110" type="standard" depart="3360.06" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5111" type="standard" depart="3360.06" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5112" type="standard" depart="3361.15" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_5113" type="standard" depart="3361.18" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5114" type="standard" depart="3362.17" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5115" type="standard" depart="3363.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5116" type="standard" depart="3363.48" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5117" type="standard" depart="3363.73" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5118" type="standard" depart="3364.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5119" type="standard" depart="3365.21" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_5120" type="standard" depart="3365.25" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_5121" type="standard" depart="3365.25" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_5122" type="standard" depart="3365.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_5123" type="standard" depart="3365.85" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5124" type="standard" depart="3366.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5125" type="standard" depart="3366.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5126" type="standard" depart="3366.29" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_5127" type="standard" depart="3366.57" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5128" type="standard" depart="3368.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_5129" type="standard" depart="3368.27" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5130" type="standard" depart="3368.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5131" type="standard" depart="3370.97" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5132" type="standard" depart="3371.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_5133" type="standard" depart="3372.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5134" type="standard" depart="3372.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5135" type="standard" depart="3373.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5136" type="standard" depart="3373.36" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_5137" type="standard" depart="3374.05" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5138" type="standard" depart="3374.52" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5139" type="standard" depart="3374.78" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5140" type="standard" depart="3375.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5141" type="standard" depart="3375.03" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5142" type="standard" depart="3375.32" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_5143" type="standard" depart="3375.47" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5144" type="standard" depart="3375.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5145" type="standard" depart="3376.35" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5146" type="standard" depart="3376.46" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5147" type="standard" depart="3377.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5148" type="standard" depart="3377.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_5149" type="standard" depart="3377.83" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_5150" type="standard" depart="3378.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5151" type="standard" depart="3380.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5152" type="standard" depart="3381.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5153" type="standard" depart="3381.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5154" type="standard" depart="3381.40" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_5155" type="standard" depart="3381.49" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5156" type="standard" depart="3383.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5157" type="standard" depart="3383.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5158" type="standard" depart="3384.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5159" type="standard" depart="3385.36" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5160" type="standard" depart="3386.60" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5161" type="standard" depart="3387.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_5162" type="standard" depart="3388.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5163" type="standard" depart="3388.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5164" type="standard" depart="3388.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5165" type="standard" depart="3389.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_5166" type="standard" depart="3390.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_5167" type="standard" depart="3390.67" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5168" type="standard" depart="3391.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5169" type="standard" depart="3391.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5170" type="standard" depart="3392.09" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5171" type="standard" depart="3393.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5172" type="standard" depart="3394.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5173" type="standard" depart="3394.22" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5174" type="standard" depart="3394.29" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5175" type="standard" depart="3394.78" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5176" type="standard" depart="3394.93" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5177" type="standard" depart="3395.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5178" type="standard" depart="3395.62" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5179" type="standard" depart="3395.75" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5180" type="standard" depart="3395.85" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_5181" type="standard" depart="3396.50" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5182" type="standard" depart="3396.73" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_5183" type="standard" depart="3397.32" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5184" type="standard" depart="3397.72" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_5185" type="standard" depart="3397.79" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5186" type="standard" depart="3397.79" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_5187" type="standard" depart="3397.81" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5188" type="standard" depart="3398.86" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_5189" type="standard" depart="3398.96" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_5190" type="standard" depart="3399.02" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5191" type="standard" depart="3399.71" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_5192" type="standard" depart="3399.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_5193" type="standard" depart="3400.49" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5194" type="standard" depart="3403.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5195" type="standard" depart="3403.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5196" type="standard" depart="3403.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5197" type="standard" depart="3405.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_5198" type="standard" depart="3405.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_5199" type="standard" depart="3406.19" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_5200" type="standard" depart="3406.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5201" type="standard" depart="3407.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5202" type="standard" depart="3408.98" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5203" type="standard" depart="3409.01" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5204" type="standard" depart="3409.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5205" type="standard" depart="3409.14" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5206" type="standard" depart="3409.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5207" type="standard" depart="3410.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5208" type="standard" depart="3410.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5209" type="standard" depart="3412.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5210" type="standard" depart="3413.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5211" type="standard" depart="3413.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5212" type="standard" depart="3417.12" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5213" type="standard" depart="3417.17" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5214" type="standard" depart="3417.74" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5215" type="standard" depart="3417.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5216" type="standard" depart="3419.03" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5217" type="standard" depart="3419.13" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5218" type="standard" depart="3419.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_5219" type="standard" depart="3419.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5220" type="standard" depart="3419.58" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5221" type="standard" depart="3419.76" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_5222" type="standard" depart="3419.82" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_5223" type="standard" depart="3421.10" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5224" type="standard" depart="3422.50" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_5225" type="standard" depart="3422.72" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5226" type="standard" depart="3422.73" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_5227" type="standard" depart="3423.18" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5228" type="standard" depart="3423.47" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5229" type="standard" depart="3423.55" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5230" type="standard" depart="3423.58" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5231" type="standard" depart="3424.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_5232" type="standard" depart="3424.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5233" type="standard" depart="3424.87" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5234" type="standard" depart="3425.04" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5235" type="standard" depart="3426.57" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5236" type="standard" depart="3427.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5237" type="standard" depart="3427.71" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5238" type="standard" depart="3427.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5239" type="standard" depart="3428.23" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_5240" type="standard" depart="3428.25" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5241" type="standard" depart="3428.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5242" type="standard" depart="3428.38" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5243" type="standard" depart="3428.43" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5244" type="standard" depart="3428.43" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5245" type="standard" depart="3428.88" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_5246" type="standard" depart="3428.89" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5247" type="standard" depart="3429.14" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5248" type="standard" depart="3429.81" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5249" type="standard" depart="3430.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5250" type="standard" depart="3431.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5251" type="standard" depart="3431.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5252" type="standard" depart="3431.46" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5253" type="standard" depart="3431.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5254" type="standard" depart="3432.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_5255" type="standard" depart="3432.40" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5256" type="standard" depart="3432.86" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_5257" type="standard" depart="3432.87" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5258" type="standard" depart="3433.23" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5259" type="standard" depart="3433.75" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_5260" type="standard" depart="3433.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5261" type="standard" depart="3436.34" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5262" type="standard" depart="3436.58" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_5263" type="standard" depart="3436.98" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5264" type="standard" depart="3437.03" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_5265" type="standard" depart="3437.06" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5266" type="standard" depart="3438.43" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_5267" type="standard" depart="3438.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5268" type="standard" depart="3438.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5269" type="standard" depart="3442.40" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5270" type="standard" depart="3442.64" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_5271" type="standard" depart="3443.05" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_5272" type="standard" depart="3444.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_5273" type="standard" depart="3445.63" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_5274" type="standard" depart="3446.13" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5275" type="standard" depart="3446.21" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_5276" type="standard" depart="3446.31" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5277" type="standard" depart="3446.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5278" type="standard" depart="3446.39" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_5279" type="standard" depart="3446.45" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5280" type="standard" depart="3446.46" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5281" type="standard" depart="3446.79" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5282" type="standard" depart="3446.98" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5283" type="standard" depart="3447.18" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5284" type="standard" depart="3447.43" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5285" type="standard" depart="3447.73" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5286" type="standard" depart="3448.34" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_5287" type="standard" depart="3448.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5288" type="standard" depart="3449.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_5289" type="standard" depart="3451.80" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5290" type="standard" depart="3452.18" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_5291" type="standard" depart="3452.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5292" type="standard" depart="3452.39" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5293" type="standard" depart="3452.88" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5294" type="standard" depart="3452.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_5295" type="standard" depart="3453.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5296" type="standard" depart="3455.38" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5297" type="standard" depart="3455.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5298" type="standard" depart="3456.39" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5299" type="standard" depart="3456.78" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_5300" type="standard" depart="3456.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5301" type="standard" depart="3457.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_5302" type="standard" depart="3457.47" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_5303" type="standard" depart="3457.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5304" type="standard" depart="3459.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5305" type="standard" depart="3459.85" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5306" type="standard" depart="3459.86" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5307" type="standard" depart="3460.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5308" type="standard" depart="3460.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5309" type="standard" depart="3461.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5310" type="standard" depart="3462.64" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5311" type="standard" depart="3463.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5312" type="standard" depart="3464.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5313" type="standard" depart="3464.64" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5314" type="standard" depart="3467.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5315" type="standard" depart="3467.16" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5316" type="standard" depart="3467.69" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5317" type="standard" depart="3468.62" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5318" type="standard" depart="3470.22" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5319" type="standard" depart="3470.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_5320" type="standard" depart="3470.36" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_5321" type="standard" depart="3470.53" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5322" type="standard" depart="3471.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5323" type="standard" depart="3471.73" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5324" type="standard" depart="3471.76" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5325" type="standard" depart="3471.76" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5326" type="standard" depart="3471.89" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5327" type="standard" depart="3471.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5328" type="standard" depart="3472.24" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_1"/></vehicle>
  <vehicle id="flow_5329" type="standard" depart="3473.18" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5330" type="standard" depart="3474.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5331" type="standard" depart="3475.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_5332" type="standard" depart="3475.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5333" type="standard" depart="3476.01" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5334" type="standard" depart="3476.40" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5335" type="standard" depart="3476.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5336" type="standard" depart="3476.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5337" type="standard" depart="3476.74" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1"/></vehicle>
  <vehicle id="flow_5338" type="standard" depart="3477.10" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5339" type="standard" depart="3481.18" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5340" type="standard" depart="3482.28" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_5341" type="standard" depart="3482.51" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5342" type="standard" depart="3482.69" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5343" type="standard" depart="3484.46" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_5344" type="standard" depart="3484.49" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_5345" type="standard" depart="3484.56" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5346" type="standard" depart="3486.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5347" type="standard" depart="3486.91" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5348" type="standard" depart="3487.27" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_5349" type="standard" depart="3489.68" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_5350" type="standard" depart="3489.78" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5351" type="standard" depart="3490.02" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5352" type="standard" depart="3490.58" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_5353" type="standard" depart="3490.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5354" type="standard" depart="3490.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5355" type="standard" depart="3494.61" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5356" type="standard" depart="3495.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5357" type="standard" depart="3496.94" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5358" type="standard" depart="3499.31" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5359" type="standard" depart="3499.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5360" type="standard" depart="3500.10" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1"/></vehicle>
  <vehicle id="flow_5361" type="standard" depart="3501.16" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5362" type="standard" depart="3501.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5363" type="standard" depart="3501.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_5364" type="standard" depart="3501.28" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5365" type="standard" depart="3501.62" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_5366" type="standard" depart="3503.93" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5367" type="standard" depart="3504.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5368" type="standard" depart="3505.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_5369" type="standard" depart="3505.70" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5370" type="standard" depart="3505.73" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_5371" type="standard" depart="3505.82" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5372" type="standard" depart="3505.88" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5373" type="standard" depart="3505.88" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_5374" type="standard" depart="3506.40" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5375" type="standard" depart="3506.40" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5376" type="standard" depart="3507.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5377" type="standard" depart="3508.12" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_5378" type="standard" depart="3508.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5379" type="standard" depart="3509.05" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5380" type="standard" depart="3509.14" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_5381" type="standard" depart="3509.83" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_5382" type="standard" depart="3509.86" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_5383" type="standard" depart="3510.40" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5384" type="standard" depart="3510.41" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_5385" type="standard" depart="3510.46" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_5386" type="standard" depart="3510.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_5387" type="standard" depart="3510.69" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5388" type="standard" depart="3510.69" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_5389" type="standard" depart="3510.69" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5390" type="standard" depart="3511.08" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5391" type="standard" depart="3511.57" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_5392" type="standard" depart="3511.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5393" type="standard" depart="3512.47" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5394" type="standard" depart="3512.47" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_5395" type="standard" depart="3515.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5396" type="standard" depart="3517.22" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5397" type="standard" depart="3517.33" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_5398" type="standard" depart="3518.15" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_5399" type="standard" depart="3524.94" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5400" type="standard" depart="3525.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_5401" type="standard" depart="3526.03" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_5402" type="standard" depart="3527.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5403" type="standard" depart="3529.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5404" type="standard" depart="3531.77" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5405" type="standard" depart="3532.15" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_2"/></vehicle>
  <vehicle id="flow_5406" type="standard" depart="3532.76" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5407" type="standard" depart="3533.99" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5408" type="standard" depart="3535.43" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5409" type="standard" depart="3535.44" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5410" type="standard" depart="3535.74" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5411" type="standard" depart="3536.69" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5412" type="standard" depart="3536.91" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_5413" type="standard" depart="3537.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5414" type="standard" depart="3539.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_5415" type="standard" depart="3539.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5416" type="standard" depart="3542.77" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5417" type="standard" depart="3543.83" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5418" type="standard" depart="3546.93" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5419" type="standard" depart="3548.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_5420" type="standard" depart="3549.68" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5421" type="standard" depart="3552.23" departLane="best" departSpeed="max"><route edges="road_5_1_2 road_4_1_3"/></vehicle>
  <vehicle id="flow_5422" type="standard" depart="3553.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5423" type="standard" depart="3553.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5424" type="standard" depart="3554.05" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5425" type="standard" depart="3555.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_5426" type="standard" depart="3555.69" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_5427" type="standard" depart="3555.71" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5428" type="standard" depart="3555.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5429" type="standard" depart="3556.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_5430" type="standard" depart="3556.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_5431" type="standard" depart="3557.26" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5432" type="standard" depart="3559.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5433" type="standard" depart="3559.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5434" type="standard" depart="3561.57" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5435" type="standard" depart="3562.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_5436" type="standard" depart="3566.23" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5437" type="standard" depart="3566.42" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5438" type="standard" depart="3568.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5439" type="standard" depart="3568.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_5440" type="standard" depart="3568.78" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_5441" type="standard" depart="3569.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5442" type="standard" depart="3569.54" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5443" type="standard" depart="3569.63" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5444" type="standard" depart="3570.12" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5445" type="standard" depart="3571.50" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5446" type="standard" depart="3573.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5447" type="standard" depart="3574.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5448" type="standard" depart="3575.52" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1"/></vehicle>
  <vehicle id="flow_5449" type="standard" depart="3577.96" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5450" type="standard" depart="3579.54" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5451" type="standard" depart="3579.80" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_1 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5452" type="standard" depart="3579.83" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5453" type="standard" depart="3579.84" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5454" type="standard" depart="3579.99" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5455" type="standard" depart="3580.45" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5456" type="standard" depart="3580.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5457" type="standard" depart="3580.48" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_5458" type="standard" depart="3582.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5459" type="standard" depart="3582.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5460" type="standard" depart="3583.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_5461" type="standard" depart="3583.81" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_5462" type="standard" depart="3583.82" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_5463" type="standard" depart="3583.82" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5464" type="standard" depart="3585.26" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5465" type="standard" depart="3585.33" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_5466" type="standard" depart="3585.89" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1"/></vehicle>
  <vehicle id="flow_5467" type="standard" depart="3588.11" departLane="best" departSpeed="max"><route edges="road_4_0_1 road_4_1_0"/></vehicle>
  <vehicle id="flow_5468" type="standard" depart="3588.69" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_5469" type="standard" depart="3589.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_5470" type="standard" depart="3589.44" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5471" type="standard" depart="3590.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5472" type="standard" depart="3590.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1"/></vehicle>
  <vehicle id="flow_5473" type="standard" depart="3590.14" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5474" type="standard" depart="3591.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5475" type="standard" depart="3591.76" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_5476" type="standard" depart="3591.84" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_5477" type="standard" depart="3592.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_5478" type="standard" depart="3593.73" departLane="best" departSpeed="max"><route edges="road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1"/></vehicle>
  <vehicle id="flow_5479" type="standard" depart="3594.50" departLane="best" departSpeed="max"><route edges="road_3_0_1 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1"/></vehicle>
  <vehicle id="flow_5480" type="standard" depart="3595.18" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1"/></vehicle>
  <vehicle id="flow_5481" type="standard" depart="3595.28" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_5482" type="standard" depart="3595.44" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_5483" type="standard" depart="3595.73" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5484" type="standard" depart="3596.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5485" type="standard" depart="3596.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_5486" type="standard" depart="3597.69" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_5487" type="standard" depart="3598.05" departLane="best" departSpeed="max"><route edges="road_3_4_3 road_3_3_0 road_4_3_1"/></vehicle>
  <vehicle id="flow_5488" type="standard" depart="3598.18" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1"/></vehicle>
  <vehicle id="flow_5489" type="standard" depart="3598.45" departLane="best" departSpeed="max"><route edges="road_1_0_1 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_1"/></vehicle>
  <vehicle id="flow_5490" type="standard" depart="3598.54" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_5491" type="standard" depart="3599.50" departLane="best" departSpeed="max"><route edges="road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_5492" type="standard" depart="3599.87" departLane="best" departSpeed="max"><route edges="road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_5493" type="standard" depart="3599.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1"/></vehicle>
</routes>
