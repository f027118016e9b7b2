<routes>
  <vType id="standard" length="5" minGap="2.5" accel="2.0" decel="4.5" maxSpeed="11.111" tau="2" sigma="0" speedDev="0"/>
  <vehicle id="flow_0" type="standard" depart="0.02" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1" type="standard" depart="0.05" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2" type="standard" depart="0.16" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_3" type="standard" depart="0.20" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_4" type="standard" depart="1.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_5" type="standard" depart="1.19" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_6" type="standard" depart="3.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_7" type="standard" depart="3.56" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_8" type="standard" depart="5.86" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_9" type="standard" depart="6.50" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_10" type="standard" depart="6.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_11" type="standard" depart="7.54" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_12" type="standard" depart="7.97" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_13" type="standard" depart="8.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_14" type="standard" depart="10.34" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_15" type="standard" depart="10.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_16" type="standard" depart="11.28" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_17" type="standard" depart="12.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_18" type="standard" depart="15.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_19" type="standard" depart="15.79" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_20" type="standard" depart="15.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_21" type="standard" depart="16.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_22" type="standard" depart="17.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_23" type="standard" depart="18.15" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_24" type="standard" depart="20.21" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_25" type="standard" depart="20.91" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_26" type="standard" depart="22.82" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_27" type="standard" depart="27.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_28" type="standard" depart="27.94" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_29" type="standard" depart="30.92" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_30" type="standard" depart="33.68" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_31" type="standard" depart="34.28" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_32" type="standard" depart="34.78" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_33" type="standard" depart="34.91" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_34" type="standard" depart="34.91" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_35" type="standard" depart="36.87" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_36" type="standard" depart="39.49" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_37" type="standard" depart="39.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_38" type="standard" depart="39.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_39" type="standard" depart="43.44" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_40" type="standard" depart="43.62" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_41" type="standard" depart="44.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_42" type="standard" depart="44.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_43" type="standard" depart="48.82" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_44" type="standard" depart="50.03" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_45" type="standard" depart="50.04" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_46" type="standard" depart="54.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_47" type="standard" depart="55.04" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_48" type="standard" depart="55.28" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_49" type="standard" depart="55.83" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_50" type="standard" depart="55.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_51" type="standard" depart="58.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_52" type="standard" depart="61.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_53" type="standard" depart="68.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_54" type="standard" depart="69.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_55" type="standard" depart="69.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_56" type="standard" depart="71.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_57" type="standard" depart="71.75" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_58" type="standard" depart="74.35" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_59" type="standard" depart="74.43" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_60" type="standard" depart="78.21" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_61" type="standard" depart="78.22" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_62" type="standard" depart="82.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_63" type="standard" depart="82.51" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_64" type="standard" depart="83.16" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_65" type="standard" depart="83.71" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_66" type="standard" depart="84.95" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_67" type="standard" depart="85.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_68" type="standard" depart="87.42" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_69" type="standard" depart="89.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_70" type="standard" depart="93.39" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_71" type="standard" depart="93.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_72" type="standard" depart="96.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_73" type="standard" depart="96.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_74" type="standard" depart="96.80" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_75" type="standard" depart="97.10" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_76" type="standard" depart="97.58" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_77" type="standard" depart="97.61" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_78" type="standard" depart="98.28" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_79" type="standard" depart="98.62" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_80" type="standard" depart="99.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_81" type="standard" depart="100.01" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_82" type="standard" depart="109.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_83" type="standard" depart="112.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_84" type="standard" depart="112.87" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_85" type="standard" depart="113.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_86" type="standard" depart="114.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_87" type="standard" depart="114.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_88" type="standard" depart="115.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_89" type="standard" depart="116.06" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_90" type="standard" depart="118.33" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_91" type="standard" depart="121.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_92" type="standard" depart="122.39" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_93" type="standard" depart="122.39" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_94" type="standard" depart="124.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_95" type="standard" depart="124.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_96" type="standard" depart="126.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_97" type="standard" depart="127.79" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_98" type="standard" depart="127.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_99" type="standard" depart="129.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_100" type="standard" depart="129.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_101" type="standard" depart="131.54" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_102" type="standard" depart="137.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_103" type="standard" depart="137.04" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_104" type="standard" depart="137.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_105" type="standard" depart="142.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_106" type="standard" depart="142.66" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_107" type="standard" depart="142.67" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_108" type="standard" depart="144.39" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_109" type="standard" depart="144.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_110" type="standard" depart="144.76" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_111" type="standard" depart="145.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_112" type="standard" depart="145.88" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_113" type="standard" depart="145.88" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_114" type="standard" depart="146.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_115" type="standard" depart="147.95" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_116" type="standard" depart="150.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_117" type="standard" depart="150.35" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_118" type="standard" depart="152.94" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_119" type="standard" depart="160.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_120" type="standard" depart="162.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_121" type="standard" depart="162.97" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_122" type="standard" depart="163.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_123" type="standard" depart="163.74" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_124" type="standard" depart="164.16" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_125" type="standard" depart="166.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_126" type="standard" depart="168.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_127" type="standard" depart="169.88" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_128" type="standard" depart="173.70" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_129" type="standard" depart="173.81" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_130" type="standard" depart="176.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_131" type="standard" depart="178.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_132" type="standard" depart="178.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_133" type="standard" depart="178.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_134" type="standard" depart="179.37" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_135" type="standard" depart="180.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_136" type="standard" depart="180.38" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_137" type="standard" depart="180.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_138" type="standard" depart="180.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_139" type="standard" depart="182.56" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_140" type="standard" depart="182.79" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_141" type="standard" depart="183.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_142" type="standard" depart="183.44" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_143" type="standard" depart="183.44" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_144" type="standard" depart="190.71" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_145" type="standard" depart="195.62" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_146" type="standard" depart="196.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_147" type="standard" depart="197.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_148" type="standard" depart="203.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_149" type="standard" depart="204.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_150" type="standard" depart="205.39" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_151" type="standard" depart="206.07" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_152" type="standard" depart="206.18" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_2 road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_153" type="standard" depart="209.37" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_154" type="standard" depart="211.28" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_155" type="standard" depart="211.52" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_156" type="standard" depart="211.62" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_157" type="standard" depart="212.74" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_158" type="standard" depart="212.80" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_159" type="standard" depart="213.28" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_160" type="standard" depart="214.22" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_161" type="standard" depart="215.82" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_162" type="standard" depart="217.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_163" type="standard" depart="218.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_164" type="standard" depart="218.05" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_165" type="standard" depart="218.78" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_166" type="standard" depart="218.80" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_167" type="standard" depart="221.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_168" type="standard" depart="222.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_169" type="standard" depart="223.16" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_170" type="standard" depart="223.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_171" type="standard" depart="223.60" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_172" type="standard" depart="224.53" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_173" type="standard" depart="224.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_174" type="standard" depart="225.28" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_175" type="standard" depart="226.99" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_176" type="standard" depart="229.36" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_177" type="standard" depart="229.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_178" type="standard" depart="229.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_179" type="standard" depart="229.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_180" type="standard" depart="230.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_181" type="standard" depart="232.12" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_182" type="standard" depart="233.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_183" type="standard" depart="234.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_184" type="standard" depart="235.08" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_185" type="standard" depart="235.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_186" type="standard" depart="236.62" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_187" type="standard" depart="236.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_188" type="standard" depart="240.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_189" type="standard" depart="242.99" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_190" type="standard" depart="246.66" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_191" type="standard" depart="247.32" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_192" type="standard" depart="247.45" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_193" type="standard" depart="249.57" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_194" type="standard" depart="250.90" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_195" type="standard" depart="252.23" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_196" type="standard" depart="255.32" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_197" type="standard" depart="260.17" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_198" type="standard" depart="263.32" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_199" type="standard" depart="268.48" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_200" type="standard" depart="271.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_201" type="standard" depart="271.75" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_202" type="standard" depart="273.68" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_203" type="standard" depart="274.29" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_204" type="standard" depart="274.49" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_205" type="standard" depart="277.12" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_206" type="standard" depart="278.42" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_207" type="standard" depart="280.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_208" type="standard" depart="280.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_209" type="standard" depart="280.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_210" type="standard" depart="280.79" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_211" type="standard" depart="280.97" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_212" type="standard" depart="280.99" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_213" type="standard" depart="281.00" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_214" type="standard" depart="281.77" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_215" type="standard" depart="281.79" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_216" type="standard" depart="282.77" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_217" type="standard" depart="282.80" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_218" type="standard" depart="283.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_219" type="standard" depart="285.76" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_220" type="standard" depart="286.21" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_221" type="standard" depart="287.30" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_222" type="standard" depart="287.58" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_223" type="standard" depart="288.16" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_224" type="standard" depart="288.16" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_225" type="standard" depart="288.57" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_226" type="standard" depart="288.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_227" type="standard" depart="290.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_228" type="standard" depart="290.80" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_229" type="standard" depart="292.22" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_230" type="standard" depart="294.79" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_231" type="standard" depart="295.18" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_232" type="standard" depart="297.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_233" type="standard" depart="297.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_234" type="standard" depart="297.07" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_235" type="standard" depart="297.24" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_236" type="standard" depart="298.38" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_237" type="standard" depart="299.15" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_238" type="standard" depart="299.25" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_239" type="standard" depart="299.91" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_240" type="standard" depart="299.96" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_241" type="standard" depart="300.00" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_242" type="standard" depart="300.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_243" type="standard" depart="300.01" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_244" type="standard" depart="300.02" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_245" type="standard" depart="300.02" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_246" type="standard" depart="300.04" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_247" type="standard" depart="300.04" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_248" type="standard" depart="300.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_249" type="standard" depart="300.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_250" type="standard" depart="300.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_251" type="standard" depart="300.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_252" type="standard" depart="300.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_253" type="standard" depart="301.11" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_254" type="standard" depart="301.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_255" type="standard" depart="301.71" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_256" type="standard" depart="302.60" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_257" type="standard" depart="302.65" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_258" type="standard" depart="302.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_259" type="standard" depart="304.01" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_260" type="standard" depart="305.09" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_261" type="standard" depart="305.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_262" type="standard" depart="305.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_263" type="standard" depart="310.18" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_264" type="standard" depart="310.27" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_265" type="standard" depart="310.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_266" type="standard" depart="310.92" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_267" type="standard" depart="313.11" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_268" type="standard" depart="317.60" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_269" type="standard" depart="317.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_270" type="standard" depart="318.33" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_271" type="standard" depart="318.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_272" type="standard" depart="319.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_273" type="standard" depart="321.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_274" type="standard" depart="323.60" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_275" type="standard" depart="325.20" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_276" type="standard" depart="327.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_277" type="standard" depart="327.41" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_278" type="standard" depart="327.42" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_279" type="standard" depart="328.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_280" type="standard" depart="329.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_281" type="standard" depart="329.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_282" type="standard" depart="330.30" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_283" type="standard" depart="330.36" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_284" type="standard" depart="331.21" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_285" type="standard" depart="331.50" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_286" type="standard" depart="331.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_287" type="standard" depart="332.04" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_288" type="standard" depart="332.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_289" type="standard" depart="332.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_290" type="standard" depart="333.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_291" type="standard" depart="333.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_292" type="standard" depart="333.82" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_293" type="standard" depart="334.21" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_294" type="standard" depart="334.55" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_295" type="standard" depart="336.12" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_296" type="standard" depart="336.18" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_297" type="standard" depart="341.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_298" type="standard" depart="341.46" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_299" type="standard" depart="342.28" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_3 road_2_3_0 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_300" type="standard" depart="344.86" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_301" type="standard" depart="345.41" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_302" type="standard" depart="345.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_303" type="standard" depart="345.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_304" type="standard" depart="346.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_305" type="standard" depart="351.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_306" type="standard" depart="351.85" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_307" type="standard" depart="352.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_308" type="standard" depart="352.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_309" type="standard" depart="352.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_310" type="standard" depart="352.94" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_311" type="standard" depart="353.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_312" type="standard" depart="353.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_313" type="standard" depart="356.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_314" type="standard" depart="358.17" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_315" type="standard" depart="358.87" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_316" type="standard" depart="361.21" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_317" type="standard" depart="361.64" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_318" type="standard" depart="361.83" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_319" type="standard" depart="365.81" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_320" type="standard" depart="365.88" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_321" type="standard" depart="366.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_322" type="standard" depart="367.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_323" type="standard" depart="367.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_324" type="standard" depart="368.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_325" type="standard" depart="368.82" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_326" type="standard" depart="368.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_327" type="standard" depart="369.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_328" type="standard" depart="369.60" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_329" type="standard" depart="370.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_330" type="standard" depart="370.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_331" type="standard" depart="371.51" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_332" type="standard" depart="371.54" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_333" type="standard" depart="372.32" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_334" type="standard" depart="372.35" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_335" type="standard" depart="373.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_336" type="standard" depart="374.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_337" type="standard" depart="375.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_338" type="standard" depart="375.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_339" type="standard" depart="377.18" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_340" type="standard" depart="378.06" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_341" type="standard" depart="378.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_342" type="standard" depart="382.71" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_343" type="standard" depart="383.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_344" type="standard" depart="385.85" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_345" type="standard" depart="385.87" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_346" type="standard" depart="386.23" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_347" type="standard" depart="391.36" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_348" type="standard" depart="393.06" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_349" type="standard" depart="398.37" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_350" type="standard" depart="398.64" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_351" type="standard" depart="399.53" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_352" type="standard" depart="400.84" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_353" type="standard" depart="401.30" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_354" type="standard" depart="401.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_355" type="standard" depart="402.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_356" type="standard" depart="403.98" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_357" type="standard" depart="404.53" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_358" type="standard" depart="405.55" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_359" type="standard" depart="406.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_360" type="standard" depart="409.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_361" type="standard" depart="412.79" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_2 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_362" type="standard" depart="418.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_363" type="standard" depart="418.95" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_364" type="standard" depart="419.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_365" type="standard" depart="422.15" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_366" type="standard" depart="422.51" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_367" type="standard" depart="423.20" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_368" type="standard" depart="425.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_369" type="standard" depart="426.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_370" type="standard" depart="426.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_371" type="standard" depart="426.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_372" type="standard" depart="429.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_373" type="standard" depart="430.32" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_374" type="standard" depart="430.62" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_375" type="standard" depart="432.25" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_376" type="standard" depart="435.66" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_377" type="standard" depart="436.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_378" type="standard" depart="438.97" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_379" type="standard" depart="440.46" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_380" type="standard" depart="440.59" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_381" type="standard" depart="442.30" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_382" type="standard" depart="442.88" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_1"/></vehicle>
  <vehicle id="flow_383" type="standard" depart="444.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_384" type="standard" depart="444.63" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_385" type="standard" depart="445.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_386" type="standard" depart="446.47" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_387" type="standard" depart="448.87" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_388" type="standard" depart="450.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_389" type="standard" depart="453.86" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_390" type="standard" depart="454.52" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_391" type="standard" depart="454.79" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_392" type="standard" depart="454.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_393" type="standard" depart="455.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_394" type="standard" depart="456.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_395" type="standard" depart="456.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_396" type="standard" depart="460.84" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_397" type="standard" depart="460.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_398" type="standard" depart="462.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_399" type="standard" depart="465.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_400" type="standard" depart="468.39" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_401" type="standard" depart="469.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_402" type="standard" depart="469.55" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_403" type="standard" depart="470.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_404" type="standard" depart="472.35" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_405" type="standard" depart="483.00" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_406" type="standard" depart="483.79" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_407" type="standard" depart="483.85" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_408" type="standard" depart="486.62" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_409" type="standard" depart="486.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_410" type="standard" depart="489.66" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_411" type="standard" depart="489.69" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_412" type="standard" depart="489.74" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_413" type="standard" depart="492.13" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_414" type="standard" depart="492.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_2 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_415" type="standard" depart="493.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_416" type="standard" depart="493.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_417" type="standard" depart="493.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_418" type="standard" depart="493.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_419" type="standard" depart="493.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_420" type="standard" depart="493.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_421" type="standard" depart="494.84" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_422" type="standard" depart="494.89" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_423" type="standard" depart="495.45" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_424" type="standard" depart="496.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_425" type="standard" depart="498.55" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_426" type="standard" depart="499.59" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_427" type="standard" depart="505.77" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_428" type="standard" depart="505.79" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_429" type="standard" depart="506.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_430" type="standard" depart="508.57" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_431" type="standard" depart="508.69" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_432" type="standard" depart="509.01" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_433" type="standard" depart="512.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_434" type="standard" depart="513.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_435" type="standard" depart="519.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_436" type="standard" depart="520.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_437" type="standard" depart="520.45" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_438" type="standard" depart="520.77" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_439" type="standard" depart="520.80" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_440" type="standard" depart="521.39" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_441" type="standard" depart="521.40" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_442" type="standard" depart="522.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_443" type="standard" depart="523.21" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_444" type="standard" depart="526.57" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_445" type="standard" depart="526.68" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_446" type="standard" depart="526.90" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_447" type="standard" depart="527.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_448" type="standard" depart="527.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_449" type="standard" depart="527.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_450" type="standard" depart="528.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_451" type="standard" depart="532.44" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_452" type="standard" depart="532.54" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_453" type="standard" depart="533.69" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_454" type="standard" depart="533.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_455" type="standard" depart="533.77" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_456" type="standard" depart="533.98" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_457" type="standard" depart="536.12" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_458" type="standard" depart="538.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_459" type="standard" depart="539.01" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_460" type="standard" depart="539.15" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_461" type="standard" depart="539.28" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_462" type="standard" depart="540.22" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_463" type="standard" depart="540.49" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_464" type="standard" depart="540.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_465" type="standard" depart="540.72" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_466" type="standard" depart="541.01" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_467" type="standard" depart="541.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_468" type="standard" depart="542.53" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_469" type="standard" depart="543.28" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_470" type="standard" depart="544.61" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_471" type="standard" depart="545.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_472" type="standard" depart="545.73" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_473" type="standard" depart="546.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_474" type="standard" depart="546.76" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_475" type="standard" depart="546.96" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_476" type="standard" depart="548.65" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_3 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_477" type="standard" depart="549.01" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_478" type="standard" depart="550.96" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_479" type="standard" depart="551.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_480" type="standard" depart="552.24" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_481" type="standard" depart="552.65" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_482" type="standard" depart="558.28" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_483" type="standard" depart="558.49" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_484" type="standard" depart="558.68" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_485" type="standard" depart="559.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_486" type="standard" depart="560.91" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_487" type="standard" depart="562.19" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_488" type="standard" depart="563.00" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_489" type="standard" depart="566.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_490" type="standard" depart="566.60" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_491" type="standard" depart="567.89" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_492" type="standard" depart="567.90" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_493" type="standard" depart="568.67" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_494" type="standard" depart="568.69" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_495" type="standard" depart="571.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_496" type="standard" depart="571.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_497" type="standard" depart="574.77" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_498" type="standard" depart="576.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_499" type="standard" depart="581.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_500" type="standard" depart="581.34" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_501" type="standard" depart="581.48" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_502" type="standard" depart="583.47" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_503" type="standard" depart="585.83" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_504" type="standard" depart="587.56" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_505" type="standard" depart="587.77" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_506" type="standard" depart="589.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_507" type="standard" depart="594.55" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_508" type="standard" depart="596.55" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_509" type="standard" depart="598.82" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_510" type="standard" depart="598.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_511" type="standard" depart="599.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_512" type="standard" depart="599.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_513" type="standard" depart="599.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_514" type="standard" depart="600.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_515" type="standard" depart="600.04" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_516" type="standard" depart="600.09" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_517" type="standard" depart="600.09" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_518" type="standard" depart="600.10" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_519" type="standard" depart="600.27" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_520" type="standard" depart="601.47" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_521" type="standard" depart="601.48" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_522" type="standard" depart="601.54" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_523" type="standard" depart="602.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_524" type="standard" depart="602.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_525" type="standard" depart="603.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_526" type="standard" depart="603.50" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_527" type="standard" depart="603.53" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_528" type="standard" depart="606.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_529" type="standard" depart="607.68" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_530" type="standard" depart="607.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_531" type="standard" depart="608.46" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_532" type="standard" depart="608.77" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_533" type="standard" depart="608.92" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_534" type="standard" depart="608.95" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_535" type="standard" depart="611.31" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_536" type="standard" depart="612.62" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_537" type="standard" depart="613.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_538" type="standard" depart="614.97" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_539" type="standard" depart="615.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_540" type="standard" depart="616.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_541" type="standard" depart="623.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_542" type="standard" depart="626.07" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_543" type="standard" depart="626.31" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_544" type="standard" depart="626.46" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_545" type="standard" depart="626.88" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_546" type="standard" depart="626.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_547" type="standard" depart="630.57" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_548" type="standard" depart="632.53" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_549" type="standard" depart="633.00" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_550" type="standard" depart="633.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_551" type="standard" depart="633.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_552" type="standard" depart="634.75" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_553" type="standard" depart="634.92" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_554" type="standard" depart="636.42" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_555" type="standard" depart="638.38" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_556" type="standard" depart="638.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_557" type="standard" depart="640.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_558" type="standard" depart="640.34" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_559" type="standard" depart="641.22" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_560" type="standard" depart="641.31" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_561" type="standard" depart="642.16" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_562" type="standard" depart="642.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_563" type="standard" depart="642.95" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_564" type="standard" depart="645.30" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_565" type="standard" depart="646.99" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_566" type="standard" depart="648.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_567" type="standard" depart="648.83" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_568" type="standard" depart="649.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_569" type="standard" depart="650.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_570" type="standard" depart="650.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_571" type="standard" depart="651.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_572" type="standard" depart="651.48" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_573" type="standard" depart="656.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_574" type="standard" depart="656.92" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_575" type="standard" depart="660.10" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_576" type="standard" depart="662.77" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_577" type="standard" depart="665.20" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_578" type="standard" depart="665.24" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_579" type="standard" depart="667.09" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_580" type="standard" depart="667.11" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_581" type="standard" depart="672.39" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_582" type="standard" depart="673.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_583" type="standard" depart="676.46" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_584" type="standard" depart="676.56" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_585" type="standard" depart="677.44" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_586" type="standard" depart="679.34" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_587" type="standard" depart="679.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_588" type="standard" depart="681.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_589" type="standard" depart="681.83" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_590" type="standard" depart="683.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_591" type="standard" depart="683.86" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_592" type="standard" depart="687.22" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_593" type="standard" depart="691.84" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_594" type="standard" depart="693.87" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_595" type="standard" depart="693.89" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_596" type="standard" depart="694.85" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_597" type="standard" depart="695.12" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_598" type="standard" depart="696.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_599" type="standard" depart="696.55" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_600" type="standard" depart="697.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_601" type="standard" depart="698.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_602" type="standard" depart="699.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_603" type="standard" depart="699.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_604" type="standard" depart="702.14" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_605" type="standard" depart="702.36" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_606" type="standard" depart="703.06" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_607" type="standard" depart="703.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_608" type="standard" depart="704.02" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_609" type="standard" depart="704.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_610" type="standard" depart="705.35" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_611" type="standard" depart="705.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_612" type="standard" depart="705.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_613" type="standard" depart="705.53" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_614" type="standard" depart="706.80" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_615" type="standard" depart="706.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_616" type="standard" depart="707.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_617" type="standard" depart="708.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_618" type="standard" depart="708.61" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_619" type="standard" depart="709.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_620" type="standard" depart="710.03" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_621" type="standard" depart="711.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_622" type="standard" depart="712.20" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_623" type="standard" depart="712.22" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_624" type="standard" depart="714.07" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_625" type="standard" depart="714.45" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_626" type="standard" depart="714.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_627" type="standard" depart="716.82" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_628" type="standard" depart="716.83" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_629" type="standard" depart="716.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_630" type="standard" depart="717.44" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_631" type="standard" depart="724.23" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_632" type="standard" depart="724.34" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_633" type="standard" depart="724.64" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_634" type="standard" depart="725.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_635" type="standard" depart="726.88" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_636" type="standard" depart="727.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_637" type="standard" depart="727.61" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_638" type="standard" depart="728.57" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_639" type="standard" depart="728.58" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_640" type="standard" depart="730.25" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_641" type="standard" depart="730.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_642" type="standard" depart="730.51" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_643" type="standard" depart="730.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_644" type="standard" depart="730.82" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_645" type="standard" depart="733.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_646" type="standard" depart="733.16" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_647" type="standard" depart="739.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_648" type="standard" depart="739.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_649" type="standard" depart="740.38" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_650" type="standard" depart="741.97" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_651" type="standard" depart="743.46" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_652" type="standard" depart="747.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_653" type="standard" depart="748.39" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_654" type="standard" depart="748.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_655" type="standard" depart="748.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_656" type="standard" depart="748.78" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_657" type="standard" depart="749.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_658" type="standard" depart="750.77" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_659" type="standard" depart="751.03" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_660" type="standard" depart="751.27" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_661" type="standard" depart="751.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_662" type="standard" depart="752.05" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_663" type="standard" depart="752.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_664" type="standard" depart="753.48" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_665" type="standard" depart="756.46" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_666" type="standard" depart="757.79" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_667" type="standard" depart="757.89" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_668" type="standard" depart="759.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_669" type="standard" depart="759.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_670" type="standard" depart="761.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_671" type="standard" depart="761.99" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_672" type="standard" depart="762.19" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_673" type="standard" depart="762.21" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_674" type="standard" depart="763.10" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_675" type="standard" depart="763.60" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_676" type="standard" depart="764.30" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_677" type="standard" depart="765.14" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_678" type="standard" depart="765.17" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_679" type="standard" depart="766.25" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_680" type="standard" depart="767.19" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_681" type="standard" depart="769.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_682" type="standard" depart="769.07" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_683" type="standard" depart="770.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_684" type="standard" depart="770.59" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_685" type="standard" depart="770.74" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_686" type="standard" depart="771.55" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_687" type="standard" depart="771.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_688" type="standard" depart="772.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_689" type="standard" depart="773.04" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_690" type="standard" depart="773.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_691" type="standard" depart="773.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_692" type="standard" depart="774.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_693" type="standard" depart="775.53" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_694" type="standard" depart="775.85" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_695" type="standard" depart="777.14" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_696" type="standard" depart="777.21" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_697" type="standard" depart="778.24" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_698" type="standard" depart="778.44" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_699" type="standard" depart="781.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_700" type="standard" depart="781.94" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_701" type="standard" depart="781.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_702" type="standard" depart="783.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_703" type="standard" depart="784.03" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_704" type="standard" depart="784.07" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_705" type="standard" depart="784.40" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_706" type="standard" depart="784.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_707" type="standard" depart="784.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_708" type="standard" depart="784.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_709" type="standard" depart="785.64" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_710" type="standard" depart="785.64" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_711" type="standard" depart="785.67" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_712" type="standard" depart="785.67" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_713" type="standard" depart="786.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_714" type="standard" depart="786.56" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_715" type="standard" depart="786.83" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_716" type="standard" depart="787.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_717" type="standard" depart="787.73" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_718" type="standard" depart="787.74" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_719" type="standard" depart="787.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_2 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_720" type="standard" depart="789.00" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_721" type="standard" depart="789.97" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_722" type="standard" depart="790.03" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_723" type="standard" depart="790.08" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_724" type="standard" depart="790.26" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_725" type="standard" depart="790.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_726" type="standard" depart="793.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_727" type="standard" depart="794.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_728" type="standard" depart="794.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_729" type="standard" depart="795.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_730" type="standard" depart="796.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_731" type="standard" depart="798.67" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_732" type="standard" depart="798.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_733" type="standard" depart="799.47" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_734" type="standard" depart="800.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_735" type="standard" depart="800.82" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_736" type="standard" depart="800.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_737" type="standard" depart="800.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_738" type="standard" depart="800.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_739" type="standard" depart="800.89" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_740" type="standard" depart="800.96" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_741" type="standard" depart="801.42" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_742" type="standard" depart="802.48" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_743" type="standard" depart="802.50" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_744" type="standard" depart="802.69" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_745" type="standard" depart="803.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_746" type="standard" depart="803.69" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_747" type="standard" depart="805.03" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_748" type="standard" depart="805.10" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_749" type="standard" depart="805.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_750" type="standard" depart="805.61" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_751" type="standard" depart="806.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_752" type="standard" depart="806.60" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_753" type="standard" depart="807.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_754" type="standard" depart="807.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_755" type="standard" depart="807.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_756" type="standard" depart="808.57" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_757" type="standard" depart="810.63" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_758" type="standard" depart="811.22" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_759" type="standard" depart="811.33" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_760" type="standard" depart="813.33" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_761" type="standard" depart="813.60" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_762" type="standard" depart="813.62" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_763" type="standard" depart="813.68" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_764" type="standard" depart="813.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_765" type="standard" depart="813.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_766" type="standard" depart="814.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_767" type="standard" depart="814.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_768" type="standard" depart="814.42" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_769" type="standard" depart="814.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_770" type="standard" depart="819.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_771" type="standard" depart="821.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_772" type="standard" depart="821.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_773" type="standard" depart="821.99" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_774" type="standard" depart="822.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_775" type="standard" depart="825.53" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_776" type="standard" depart="826.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_777" type="standard" depart="827.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_778" type="standard" depart="827.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_779" type="standard" depart="828.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_780" type="standard" depart="828.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_781" type="standard" depart="829.31" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_782" type="standard" depart="830.80" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_783" type="standard" depart="831.26" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_784" type="standard" depart="833.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_785" type="standard" depart="833.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_786" type="standard" depart="835.15" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_787" type="standard" depart="836.36" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_788" type="standard" depart="836.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_789" type="standard" depart="836.69" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_790" type="standard" depart="837.85" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_791" type="standard" depart="837.85" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_792" type="standard" depart="838.00" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_793" type="standard" depart="845.33" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_794" type="standard" depart="849.12" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_795" type="standard" depart="855.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_796" type="standard" depart="864.77" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_797" type="standard" depart="868.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_798" type="standard" depart="869.00" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_799" type="standard" depart="869.44" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_800" type="standard" depart="872.52" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_801" type="standard" depart="872.62" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_802" type="standard" depart="873.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_803" type="standard" depart="873.42" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_804" type="standard" depart="873.83" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_805" type="standard" depart="874.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_806" type="standard" depart="874.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_807" type="standard" depart="876.89" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_808" type="standard" depart="877.77" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_809" type="standard" depart="877.77" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_810" type="standard" depart="880.32" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_811" type="standard" depart="880.95" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_812" type="standard" depart="881.04" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_813" type="standard" depart="881.12" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_814" type="standard" depart="884.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_815" type="standard" depart="884.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_816" type="standard" depart="885.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_817" type="standard" depart="885.99" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_818" type="standard" depart="887.26" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_819" type="standard" depart="887.67" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_820" type="standard" depart="887.80" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_821" type="standard" depart="889.42" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_822" type="standard" depart="890.01" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_823" type="standard" depart="890.07" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_824" type="standard" depart="890.69" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_825" type="standard" depart="890.70" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_826" type="standard" depart="893.66" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_827" type="standard" depart="893.68" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_828" type="standard" depart="893.70" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_829" type="standard" depart="895.86" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_830" type="standard" depart="896.15" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_831" type="standard" depart="896.34" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_832" type="standard" depart="896.55" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_833" type="standard" depart="896.86" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_834" type="standard" depart="896.87" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_835" type="standard" depart="896.96" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_836" type="standard" depart="899.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_837" type="standard" depart="899.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_838" type="standard" depart="899.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_839" type="standard" depart="899.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_840" type="standard" depart="900.00" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_841" type="standard" depart="900.12" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_842" type="standard" depart="900.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_843" type="standard" depart="900.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_844" type="standard" depart="901.35" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_845" type="standard" depart="902.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_846" type="standard" depart="902.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_847" type="standard" depart="902.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_848" type="standard" depart="903.72" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_849" type="standard" depart="904.09" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_850" type="standard" depart="905.04" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_851" type="standard" depart="905.51" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_852" type="standard" depart="907.34" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_853" type="standard" depart="908.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_854" type="standard" depart="910.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_855" type="standard" depart="910.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_856" type="standard" depart="912.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_857" type="standard" depart="912.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_858" type="standard" depart="912.60" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_859" type="standard" depart="912.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_860" type="standard" depart="912.93" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_861" type="standard" depart="913.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_862" type="standard" depart="913.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_863" type="standard" depart="913.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_864" type="standard" depart="916.31" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_865" type="standard" depart="917.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_866" type="standard" depart="920.12" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_867" type="standard" depart="920.35" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_868" type="standard" depart="921.88" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_869" type="standard" depart="922.10" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_870" type="standard" depart="925.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_871" type="standard" depart="926.28" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_872" type="standard" depart="926.48" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_873" type="standard" depart="926.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_874" type="standard" depart="926.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_875" type="standard" depart="927.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_876" type="standard" depart="928.09" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_877" type="standard" depart="930.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_878" type="standard" depart="932.64" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_879" type="standard" depart="932.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_880" type="standard" depart="933.38" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_881" type="standard" depart="933.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_882" type="standard" depart="934.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_883" type="standard" depart="934.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_884" type="standard" depart="938.08" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_885" type="standard" depart="938.56" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_886" type="standard" depart="938.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_887" type="standard" depart="942.38" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_888" type="standard" depart="942.98" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_889" type="standard" depart="943.59" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_890" type="standard" depart="943.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_891" type="standard" depart="945.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_892" type="standard" depart="945.75" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_893" type="standard" depart="948.97" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_894" type="standard" depart="949.65" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_895" type="standard" depart="949.68" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_896" type="standard" depart="949.98" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_897" type="standard" depart="951.57" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_898" type="standard" depart="951.57" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_899" type="standard" depart="951.62" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_900" type="standard" depart="952.97" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_901" type="standard" depart="954.27" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_902" type="standard" depart="954.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_903" type="standard" depart="955.42" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_904" type="standard" depart="956.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_905" type="standard" depart="957.00" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_906" type="standard" depart="957.21" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_907" type="standard" depart="960.08" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_908" type="standard" depart="960.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_909" type="standard" depart="960.35" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_910" type="standard" depart="960.67" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_911" type="standard" depart="960.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_912" type="standard" depart="960.87" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_913" type="standard" depart="960.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_914" type="standard" depart="962.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_915" type="standard" depart="962.67" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_916" type="standard" depart="965.06" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_917" type="standard" depart="965.97" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_918" type="standard" depart="966.28" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_919" type="standard" depart="966.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_920" type="standard" depart="967.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_921" type="standard" depart="968.64" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_922" type="standard" depart="969.75" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_923" type="standard" depart="970.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_924" type="standard" depart="970.53" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_925" type="standard" depart="970.54" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_926" type="standard" depart="978.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_927" type="standard" depart="980.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_928" type="standard" depart="981.31" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_929" type="standard" depart="981.41" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_930" type="standard" depart="981.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_931" type="standard" depart="982.69" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_932" type="standard" depart="982.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_933" type="standard" depart="987.65" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_934" type="standard" depart="989.65" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_935" type="standard" depart="989.76" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_936" type="standard" depart="993.62" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_937" type="standard" depart="993.65" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_938" type="standard" depart="994.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_939" type="standard" depart="997.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_940" type="standard" depart="1000.54" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_941" type="standard" depart="1002.91" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_942" type="standard" depart="1008.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_943" type="standard" depart="1008.38" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_944" type="standard" depart="1015.37" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_945" type="standard" depart="1015.52" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_946" type="standard" depart="1019.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_947" type="standard" depart="1020.17" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_948" type="standard" depart="1020.18" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_949" type="standard" depart="1023.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_950" type="standard" depart="1023.59" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_951" type="standard" depart="1024.29" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_952" type="standard" depart="1024.36" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_953" type="standard" depart="1024.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_954" type="standard" depart="1024.84" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_955" type="standard" depart="1025.51" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_956" type="standard" depart="1026.03" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_957" type="standard" depart="1026.62" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_958" type="standard" depart="1026.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_959" type="standard" depart="1027.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_960" type="standard" depart="1028.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_961" type="standard" depart="1029.59" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_962" type="standard" depart="1031.23" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_963" type="standard" depart="1033.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_964" type="standard" depart="1033.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_965" type="standard" depart="1033.32" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_966" type="standard" depart="1034.08" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_967" type="standard" depart="1035.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_968" type="standard" depart="1037.06" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_969" type="standard" depart="1037.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_970" type="standard" depart="1037.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_971" type="standard" depart="1037.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_972" type="standard" depart="1038.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_973" type="standard" depart="1040.04" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_974" type="standard" depart="1040.29" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_975" type="standard" depart="1040.32" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_976" type="standard" depart="1040.64" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_977" type="standard" depart="1040.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_978" type="standard" depart="1040.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_979" type="standard" depart="1040.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_980" type="standard" depart="1042.38" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_981" type="standard" depart="1043.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_982" type="standard" depart="1043.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_983" type="standard" depart="1043.71" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_984" type="standard" depart="1045.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_985" type="standard" depart="1046.28" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_986" type="standard" depart="1046.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_987" type="standard" depart="1046.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_988" type="standard" depart="1048.63" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_989" type="standard" depart="1048.85" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_990" type="standard" depart="1049.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_991" type="standard" depart="1050.50" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_992" type="standard" depart="1050.89" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_993" type="standard" depart="1051.44" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_994" type="standard" depart="1052.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_995" type="standard" depart="1053.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_996" type="standard" depart="1053.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_997" type="standard" depart="1053.79" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_998" type="standard" depart="1054.22" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_999" type="standard" depart="1055.09" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1000" type="standard" depart="1055.52" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1001" type="standard" depart="1058.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1002" type="standard" depart="1058.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1003" type="standard" depart="1060.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1004" type="standard" depart="1064.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1005" type="standard" depart="1064.73" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1006" type="standard" depart="1065.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1007" type="standard" depart="1065.81" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1008" type="standard" depart="1066.12" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1009" type="standard" depart="1066.95" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_1010" type="standard" depart="1068.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1011" type="standard" depart="1069.12" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1012" type="standard" depart="1069.24" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1013" type="standard" depart="1069.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1014" type="standard" depart="1069.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1015" type="standard" depart="1070.40" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1016" type="standard" depart="1071.46" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1017" type="standard" depart="1072.96" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1018" type="standard" depart="1074.85" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1019" type="standard" depart="1076.76" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1020" type="standard" depart="1077.26" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1021" type="standard" depart="1077.27" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1022" type="standard" depart="1077.75" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1023" type="standard" depart="1078.03" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1024" type="standard" depart="1080.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1025" type="standard" depart="1080.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1026" type="standard" depart="1085.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1027" type="standard" depart="1085.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1028" type="standard" depart="1088.59" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1029" type="standard" depart="1088.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1030" type="standard" depart="1088.60" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1031" type="standard" depart="1091.39" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1032" type="standard" depart="1091.60" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1033" type="standard" depart="1091.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1034" type="standard" depart="1093.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1035" type="standard" depart="1093.51" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1036" type="standard" depart="1093.56" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1037" type="standard" depart="1096.78" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1038" type="standard" depart="1096.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1039" type="standard" depart="1096.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1040" type="standard" depart="1098.00" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_1041" type="standard" depart="1098.13" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_1042" type="standard" depart="1098.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1043" type="standard" depart="1099.54" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1044" type="standard" depart="1099.69" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_1045" type="standard" depart="1100.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1046" type="standard" depart="1101.35" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1047" type="standard" depart="1102.37" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1048" type="standard" depart="1103.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1049" type="standard" depart="1103.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1050" type="standard" depart="1103.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1051" type="standard" depart="1104.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1052" type="standard" depart="1104.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1053" type="standard" depart="1104.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1054" type="standard" depart="1105.62" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1055" type="standard" depart="1106.68" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1056" type="standard" depart="1110.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1057" type="standard" depart="1111.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1058" type="standard" depart="1112.40" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1059" type="standard" depart="1112.70" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1060" type="standard" depart="1114.77" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1061" type="standard" depart="1115.66" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_1062" type="standard" depart="1117.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1063" type="standard" depart="1117.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1064" type="standard" depart="1117.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1065" type="standard" depart="1117.25" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1066" type="standard" depart="1117.26" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1067" type="standard" depart="1117.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1068" type="standard" depart="1119.13" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1069" type="standard" depart="1119.72" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1070" type="standard" depart="1121.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1071" type="standard" depart="1123.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1072" type="standard" depart="1123.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1073" type="standard" depart="1124.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1074" type="standard" depart="1125.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1075" type="standard" depart="1127.84" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1076" type="standard" depart="1128.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1077" type="standard" depart="1129.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1078" type="standard" depart="1130.13" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1079" type="standard" depart="1130.38" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1080" type="standard" depart="1136.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1081" type="standard" depart="1136.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1082" type="standard" depart="1136.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1083" type="standard" depart="1137.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1084" type="standard" depart="1139.41" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_2 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1085" type="standard" depart="1139.43" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_1086" type="standard" depart="1140.35" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1087" type="standard" depart="1140.45" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1088" type="standard" depart="1141.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1089" type="standard" depart="1141.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_1090" type="standard" depart="1142.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1091" type="standard" depart="1142.53" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1092" type="standard" depart="1142.58" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1093" type="standard" depart="1142.65" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1094" type="standard" depart="1142.95" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1095" type="standard" depart="1143.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1096" type="standard" depart="1143.94" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1097" type="standard" depart="1145.30" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1098" type="standard" depart="1146.47" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1099" type="standard" depart="1146.48" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1100" type="standard" depart="1147.48" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1101" type="standard" depart="1147.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1102" type="standard" depart="1148.66" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1103" type="standard" depart="1148.67" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1104" type="standard" depart="1148.69" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1105" type="standard" depart="1148.74" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1106" type="standard" depart="1150.81" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1107" type="standard" depart="1151.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1108" type="standard" depart="1151.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1109" type="standard" depart="1152.10" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_1110" type="standard" depart="1152.54" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1111" type="standard" depart="1152.68" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1112" type="standard" depart="1152.79" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1113" type="standard" depart="1153.98" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1114" type="standard" depart="1154.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1115" type="standard" depart="1154.71" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1116" type="standard" depart="1154.78" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1117" type="standard" depart="1154.84" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1118" type="standard" depart="1157.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1119" type="standard" depart="1157.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1120" type="standard" depart="1157.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1121" type="standard" depart="1158.17" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1122" type="standard" depart="1158.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1123" type="standard" depart="1158.41" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1124" type="standard" depart="1158.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1125" type="standard" depart="1169.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1126" type="standard" depart="1169.30" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1127" type="standard" depart="1170.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1128" type="standard" depart="1172.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1129" type="standard" depart="1173.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1130" type="standard" depart="1174.13" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1131" type="standard" depart="1174.55" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1132" type="standard" depart="1175.08" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1133" type="standard" depart="1178.38" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_1134" type="standard" depart="1179.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1135" type="standard" depart="1179.61" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1136" type="standard" depart="1179.96" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1137" type="standard" depart="1180.32" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1138" type="standard" depart="1180.35" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1139" type="standard" depart="1180.81" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1140" type="standard" depart="1181.58" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1141" type="standard" depart="1181.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1142" type="standard" depart="1182.83" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1143" type="standard" depart="1185.05" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1144" type="standard" depart="1185.76" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1145" type="standard" depart="1187.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1146" type="standard" depart="1187.22" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1147" type="standard" depart="1190.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1148" type="standard" depart="1190.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1149" type="standard" depart="1192.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1150" type="standard" depart="1193.16" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1151" type="standard" depart="1193.22" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1152" type="standard" depart="1193.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1153" type="standard" depart="1194.18" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1154" type="standard" depart="1194.19" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_1155" type="standard" depart="1195.09" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1156" type="standard" depart="1195.16" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1157" type="standard" depart="1195.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1158" type="standard" depart="1195.86" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1159" type="standard" depart="1196.45" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1160" type="standard" depart="1196.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1161" type="standard" depart="1196.80" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1162" type="standard" depart="1196.90" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1163" type="standard" depart="1196.98" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1164" type="standard" depart="1197.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_1165" type="standard" depart="1197.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1166" type="standard" depart="1197.67" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1167" type="standard" depart="1198.37" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1168" type="standard" depart="1198.57" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1169" type="standard" depart="1199.26" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1170" type="standard" depart="1199.62" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_1171" type="standard" depart="1199.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1172" type="standard" depart="1199.74" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_1173" type="standard" depart="1200.05" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1174" type="standard" depart="1200.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1175" type="standard" depart="1203.45" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1176" type="standard" depart="1204.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1177" type="standard" depart="1204.95" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1178" type="standard" depart="1205.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1179" type="standard" depart="1209.75" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1180" type="standard" depart="1209.89" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1181" type="standard" depart="1217.46" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1182" type="standard" depart="1218.11" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1183" type="standard" depart="1219.22" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1184" type="standard" depart="1219.27" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1185" type="standard" depart="1219.30" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1186" type="standard" depart="1221.00" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1187" type="standard" depart="1221.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1188" type="standard" depart="1223.34" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1189" type="standard" depart="1224.97" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1190" type="standard" depart="1225.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1191" type="standard" depart="1226.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1192" type="standard" depart="1227.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1193" type="standard" depart="1227.85" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1194" type="standard" depart="1227.85" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1195" type="standard" depart="1228.21" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1196" type="standard" depart="1228.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1197" type="standard" depart="1228.76" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1198" type="standard" depart="1233.13" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_1199" type="standard" depart="1235.97" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1200" type="standard" depart="1236.48" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1201" type="standard" depart="1236.49" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1202" type="standard" depart="1238.43" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1203" type="standard" depart="1239.50" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1204" type="standard" depart="1239.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1205" type="standard" depart="1239.75" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1206" type="standard" depart="1239.75" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1207" type="standard" depart="1240.11" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1208" type="standard" depart="1240.11" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1209" type="standard" depart="1240.11" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1210" type="standard" depart="1240.17" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_1211" type="standard" depart="1241.88" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1212" type="standard" depart="1243.62" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_1213" type="standard" depart="1244.51" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1214" type="standard" depart="1246.98" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1215" type="standard" depart="1248.76" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1216" type="standard" depart="1250.74" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1217" type="standard" depart="1255.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_2 road_3_4_1"/></vehicle>
  <vehicle id="flow_1218" type="standard" depart="1256.27" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1219" type="standard" depart="1256.29" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1220" type="standard" depart="1256.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1221" type="standard" depart="1256.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1222" type="standard" depart="1256.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1223" type="standard" depart="1256.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1224" type="standard" depart="1261.15" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_1225" type="standard" depart="1261.20" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1226" type="standard" depart="1262.31" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1227" type="standard" depart="1263.78" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1228" type="standard" depart="1264.15" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1229" type="standard" depart="1265.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1230" type="standard" depart="1266.06" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1231" type="standard" depart="1270.23" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1232" type="standard" depart="1272.60" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1233" type="standard" depart="1275.86" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_1234" type="standard" depart="1276.37" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1235" type="standard" depart="1277.83" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1236" type="standard" depart="1278.01" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1237" type="standard" depart="1278.57" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1238" type="standard" depart="1280.12" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1239" type="standard" depart="1280.81" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1240" type="standard" depart="1280.81" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1241" type="standard" depart="1281.25" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1242" type="standard" depart="1281.40" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1243" type="standard" depart="1281.45" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1244" type="standard" depart="1284.14" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1245" type="standard" depart="1284.17" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1246" type="standard" depart="1284.18" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1247" type="standard" depart="1287.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1248" type="standard" depart="1288.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1249" type="standard" depart="1288.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1250" type="standard" depart="1290.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1251" type="standard" depart="1291.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1252" type="standard" depart="1292.60" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1253" type="standard" depart="1293.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1254" type="standard" depart="1294.24" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1255" type="standard" depart="1294.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1256" type="standard" depart="1299.11" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1257" type="standard" depart="1299.33" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1258" type="standard" depart="1300.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1259" type="standard" depart="1300.77" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1260" type="standard" depart="1301.47" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1261" type="standard" depart="1304.17" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1262" type="standard" depart="1305.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1263" type="standard" depart="1306.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1264" type="standard" depart="1309.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1265" type="standard" depart="1312.94" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1266" type="standard" depart="1314.13" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1267" type="standard" depart="1314.36" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1268" type="standard" depart="1314.87" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1269" type="standard" depart="1322.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1270" type="standard" depart="1325.54" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1271" type="standard" depart="1327.29" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1272" type="standard" depart="1327.43" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1273" type="standard" depart="1332.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1274" type="standard" depart="1334.40" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1275" type="standard" depart="1334.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1276" type="standard" depart="1334.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1277" type="standard" depart="1334.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1278" type="standard" depart="1335.50" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1279" type="standard" depart="1335.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1280" type="standard" depart="1336.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1281" type="standard" depart="1336.50" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1282" type="standard" depart="1336.82" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1283" type="standard" depart="1338.44" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1284" type="standard" depart="1338.77" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1285" type="standard" depart="1338.94" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1286" type="standard" depart="1339.35" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1287" type="standard" depart="1339.63" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1288" type="standard" depart="1339.99" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1289" type="standard" depart="1340.22" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1290" type="standard" depart="1341.38" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1291" type="standard" depart="1343.35" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1292" type="standard" depart="1352.59" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1293" type="standard" depart="1352.63" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1294" type="standard" depart="1352.64" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1295" type="standard" depart="1353.01" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1296" type="standard" depart="1355.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1297" type="standard" depart="1356.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1298" type="standard" depart="1356.94" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_1299" type="standard" depart="1357.36" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1300" type="standard" depart="1357.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1301" type="standard" depart="1358.43" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1302" type="standard" depart="1358.45" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1303" type="standard" depart="1360.32" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1304" type="standard" depart="1363.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1305" type="standard" depart="1364.60" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1306" type="standard" depart="1365.59" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1307" type="standard" depart="1366.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1308" type="standard" depart="1366.09" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1309" type="standard" depart="1367.23" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1310" type="standard" depart="1368.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1311" type="standard" depart="1371.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1312" type="standard" depart="1375.83" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_1313" type="standard" depart="1376.03" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1314" type="standard" depart="1378.48" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1315" type="standard" depart="1380.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1316" type="standard" depart="1382.30" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1317" type="standard" depart="1383.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1318" type="standard" depart="1384.51" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1319" type="standard" depart="1384.60" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1320" type="standard" depart="1386.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1321" type="standard" depart="1387.26" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1322" type="standard" depart="1387.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_2 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1323" type="standard" depart="1387.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1324" type="standard" depart="1388.52" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1325" type="standard" depart="1388.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1326" type="standard" depart="1388.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1327" type="standard" depart="1389.81" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1328" type="standard" depart="1391.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1329" type="standard" depart="1394.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1330" type="standard" depart="1394.84" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1331" type="standard" depart="1399.38" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1332" type="standard" depart="1400.04" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1333" type="standard" depart="1401.22" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1334" type="standard" depart="1404.70" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1335" type="standard" depart="1405.01" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1336" type="standard" depart="1405.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1337" type="standard" depart="1405.68" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1338" type="standard" depart="1407.24" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1339" type="standard" depart="1409.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1340" type="standard" depart="1410.40" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1341" type="standard" depart="1415.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1342" type="standard" depart="1415.82" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1343" type="standard" depart="1417.43" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1344" type="standard" depart="1417.82" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1345" type="standard" depart="1418.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1346" type="standard" depart="1418.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1347" type="standard" depart="1418.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1348" type="standard" depart="1419.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1349" type="standard" depart="1419.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1350" type="standard" depart="1421.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1351" type="standard" depart="1421.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1352" type="standard" depart="1427.39" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1353" type="standard" depart="1427.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1354" type="standard" depart="1428.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1355" type="standard" depart="1429.74" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1356" type="standard" depart="1430.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1357" type="standard" depart="1432.65" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1358" type="standard" depart="1433.79" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1359" type="standard" depart="1435.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1360" type="standard" depart="1440.55" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1361" type="standard" depart="1442.00" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1362" type="standard" depart="1443.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1363" type="standard" depart="1449.20" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1364" type="standard" depart="1450.51" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1365" type="standard" depart="1452.36" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1366" type="standard" depart="1454.07" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1367" type="standard" depart="1456.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1368" type="standard" depart="1467.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1369" type="standard" depart="1470.90" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1370" type="standard" depart="1470.97" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1371" type="standard" depart="1475.14" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1372" type="standard" depart="1475.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1373" type="standard" depart="1477.75" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1374" type="standard" depart="1478.85" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1375" type="standard" depart="1479.15" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1376" type="standard" depart="1480.32" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1377" type="standard" depart="1482.93" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1378" type="standard" depart="1483.18" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1379" type="standard" depart="1484.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1380" type="standard" depart="1486.57" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1381" type="standard" depart="1487.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1382" type="standard" depart="1487.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1383" type="standard" depart="1487.58" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1384" type="standard" depart="1487.58" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1385" type="standard" depart="1487.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1386" type="standard" depart="1488.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1387" type="standard" depart="1492.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1388" type="standard" depart="1493.22" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1389" type="standard" depart="1493.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1390" type="standard" depart="1493.85" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1391" type="standard" depart="1493.86" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1392" type="standard" depart="1493.92" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1393" type="standard" depart="1494.52" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_1394" type="standard" depart="1494.58" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1395" type="standard" depart="1494.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1396" type="standard" depart="1495.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1397" type="standard" depart="1495.63" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1398" type="standard" depart="1497.27" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_1399" type="standard" depart="1497.34" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_1400" type="standard" depart="1499.88" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1401" type="standard" depart="1499.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1402" type="standard" depart="1499.89" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_1403" type="standard" depart="1500.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1404" type="standard" depart="1500.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1405" type="standard" depart="1500.14" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1406" type="standard" depart="1500.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1407" type="standard" depart="1501.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1408" type="standard" depart="1502.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1409" type="standard" depart="1504.40" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1410" type="standard" depart="1506.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1411" type="standard" depart="1507.23" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1412" type="standard" depart="1507.23" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1413" type="standard" depart="1507.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1414" type="standard" depart="1508.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1415" type="standard" depart="1509.68" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1416" type="standard" depart="1509.70" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1417" type="standard" depart="1512.03" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1418" type="standard" depart="1512.31" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1419" type="standard" depart="1512.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1420" type="standard" depart="1513.27" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1421" type="standard" depart="1513.97" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1422" type="standard" depart="1519.64" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1423" type="standard" depart="1525.48" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1424" type="standard" depart="1528.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1425" type="standard" depart="1528.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1426" type="standard" depart="1531.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1427" type="standard" depart="1531.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1428" type="standard" depart="1531.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1429" type="standard" depart="1538.22" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1430" type="standard" depart="1539.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1431" type="standard" depart="1539.30" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1432" type="standard" depart="1540.33" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1433" type="standard" depart="1540.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1434" type="standard" depart="1542.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1435" type="standard" depart="1542.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1436" type="standard" depart="1545.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1437" type="standard" depart="1548.65" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1438" type="standard" depart="1549.12" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1439" type="standard" depart="1550.53" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1440" type="standard" depart="1550.54" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1441" type="standard" depart="1550.68" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1442" type="standard" depart="1550.85" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_1443" type="standard" depart="1553.13" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1444" type="standard" depart="1553.16" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1445" type="standard" depart="1553.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1446" type="standard" depart="1553.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1447" type="standard" depart="1553.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1448" type="standard" depart="1555.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1449" type="standard" depart="1558.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1450" type="standard" depart="1558.62" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1451" type="standard" depart="1558.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1452" type="standard" depart="1558.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1453" type="standard" depart="1562.62" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_1454" type="standard" depart="1564.71" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1455" type="standard" depart="1565.62" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1456" type="standard" depart="1566.41" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1457" type="standard" depart="1567.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1458" type="standard" depart="1570.51" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1459" type="standard" depart="1573.06" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_1460" type="standard" depart="1574.14" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1461" type="standard" depart="1574.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1462" type="standard" depart="1574.92" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1463" type="standard" depart="1574.93" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1464" type="standard" depart="1574.93" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1465" type="standard" depart="1575.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1466" type="standard" depart="1576.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1467" type="standard" depart="1578.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1468" type="standard" depart="1579.29" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1469" type="standard" depart="1579.65" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1470" type="standard" depart="1582.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1471" type="standard" depart="1585.94" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1472" type="standard" depart="1586.31" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1473" type="standard" depart="1590.16" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1474" type="standard" depart="1591.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1475" type="standard" depart="1591.21" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1476" type="standard" depart="1591.74" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1477" type="standard" depart="1591.85" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1478" type="standard" depart="1592.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1479" type="standard" depart="1592.56" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1480" type="standard" depart="1592.60" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1481" type="standard" depart="1595.25" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1482" type="standard" depart="1596.82" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1483" type="standard" depart="1598.70" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1484" type="standard" depart="1601.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1485" type="standard" depart="1602.57" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1486" type="standard" depart="1602.66" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1487" type="standard" depart="1604.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1488" type="standard" depart="1605.02" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1489" type="standard" depart="1605.02" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1490" type="standard" depart="1605.31" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1491" type="standard" depart="1605.42" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1492" type="standard" depart="1605.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1493" type="standard" depart="1607.30" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1494" type="standard" depart="1609.32" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1495" type="standard" depart="1609.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1496" type="standard" depart="1613.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1497" type="standard" depart="1614.33" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1498" type="standard" depart="1614.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1499" type="standard" depart="1617.64" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1500" type="standard" depart="1620.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1501" type="standard" depart="1620.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1502" type="standard" depart="1621.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1503" type="standard" depart="1621.68" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1504" type="standard" depart="1622.49" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1505" type="standard" depart="1626.48" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_1506" type="standard" depart="1626.48" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1507" type="standard" depart="1629.28" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_1508" type="standard" depart="1629.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1509" type="standard" depart="1629.99" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1510" type="standard" depart="1629.99" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1511" type="standard" depart="1630.19" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1512" type="standard" depart="1630.86" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1513" type="standard" depart="1631.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1514" type="standard" depart="1633.49" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1515" type="standard" depart="1633.49" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1516" type="standard" depart="1633.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1517" type="standard" depart="1635.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1518" type="standard" depart="1636.04" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1519" type="standard" depart="1637.71" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1520" type="standard" depart="1638.43" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1521" type="standard" depart="1638.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1522" type="standard" depart="1639.12" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1523" type="standard" depart="1639.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1524" type="standard" depart="1640.09" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1525" type="standard" depart="1644.17" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1526" type="standard" depart="1644.30" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1527" type="standard" depart="1644.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1528" type="standard" depart="1644.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1529" type="standard" depart="1644.83" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1530" type="standard" depart="1645.09" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1531" type="standard" depart="1645.11" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1532" type="standard" depart="1645.11" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1533" type="standard" depart="1645.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1534" type="standard" depart="1653.22" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1535" type="standard" depart="1655.03" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1536" type="standard" depart="1657.06" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1537" type="standard" depart="1657.18" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_1538" type="standard" depart="1657.29" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1539" type="standard" depart="1657.31" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1540" type="standard" depart="1660.70" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1541" type="standard" depart="1663.16" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1542" type="standard" depart="1663.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1543" type="standard" depart="1668.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1544" type="standard" depart="1669.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1545" type="standard" depart="1670.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1546" type="standard" depart="1670.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1547" type="standard" depart="1670.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1548" type="standard" depart="1671.12" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1549" type="standard" depart="1674.05" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1550" type="standard" depart="1675.55" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1551" type="standard" depart="1675.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1552" type="standard" depart="1675.92" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1553" type="standard" depart="1677.41" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1554" type="standard" depart="1678.01" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1555" type="standard" depart="1678.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1556" type="standard" depart="1678.62" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1557" type="standard" depart="1678.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1558" type="standard" depart="1679.06" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1559" type="standard" depart="1679.07" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1560" type="standard" depart="1679.63" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1561" type="standard" depart="1680.96" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1562" type="standard" depart="1681.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1563" type="standard" depart="1686.12" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1564" type="standard" depart="1686.12" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1565" type="standard" depart="1686.60" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1566" type="standard" depart="1686.68" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1567" type="standard" depart="1687.36" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1568" type="standard" depart="1687.93" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1569" type="standard" depart="1688.39" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1570" type="standard" depart="1689.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1571" type="standard" depart="1689.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1572" type="standard" depart="1691.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1573" type="standard" depart="1697.96" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1574" type="standard" depart="1697.97" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1575" type="standard" depart="1698.00" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1576" type="standard" depart="1699.56" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1577" type="standard" depart="1701.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1578" type="standard" depart="1702.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1579" type="standard" depart="1703.41" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_1580" type="standard" depart="1704.78" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_1581" type="standard" depart="1706.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1582" type="standard" depart="1706.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1583" type="standard" depart="1708.75" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_1584" type="standard" depart="1708.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1585" type="standard" depart="1709.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1586" type="standard" depart="1710.77" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1587" type="standard" depart="1712.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1588" type="standard" depart="1714.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1589" type="standard" depart="1715.09" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1590" type="standard" depart="1715.62" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_1591" type="standard" depart="1716.10" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1592" type="standard" depart="1716.60" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1593" type="standard" depart="1717.22" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1594" type="standard" depart="1717.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1595" type="standard" depart="1718.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1596" type="standard" depart="1718.11" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1597" type="standard" depart="1718.12" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1598" type="standard" depart="1718.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1599" type="standard" depart="1720.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1600" type="standard" depart="1722.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1601" type="standard" depart="1723.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1602" type="standard" depart="1725.30" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1603" type="standard" depart="1725.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1604" type="standard" depart="1726.98" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1605" type="standard" depart="1729.06" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1606" type="standard" depart="1729.71" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1607" type="standard" depart="1731.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1608" type="standard" depart="1732.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1609" type="standard" depart="1735.43" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1610" type="standard" depart="1735.43" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1611" type="standard" depart="1735.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_1612" type="standard" depart="1737.86" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1613" type="standard" depart="1737.87" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1614" type="standard" depart="1738.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1615" type="standard" depart="1738.47" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1616" type="standard" depart="1743.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_1617" type="standard" depart="1749.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1618" type="standard" depart="1749.27" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1619" type="standard" depart="1750.07" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1620" type="standard" depart="1751.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1621" type="standard" depart="1753.19" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1622" type="standard" depart="1759.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1623" type="standard" depart="1760.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1624" type="standard" depart="1761.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1625" type="standard" depart="1763.40" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1626" type="standard" depart="1764.14" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_1627" type="standard" depart="1764.15" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1628" type="standard" depart="1765.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1629" type="standard" depart="1765.38" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1630" type="standard" depart="1766.09" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1631" type="standard" depart="1766.31" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1632" type="standard" depart="1766.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1633" type="standard" depart="1766.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1634" type="standard" depart="1767.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1635" type="standard" depart="1772.91" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1636" type="standard" depart="1773.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1637" type="standard" depart="1777.44" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1638" type="standard" depart="1778.79" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1639" type="standard" depart="1780.68" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1640" type="standard" depart="1780.97" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_1641" type="standard" depart="1781.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1642" type="standard" depart="1781.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1643" type="standard" depart="1782.96" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1644" type="standard" depart="1783.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1645" type="standard" depart="1786.84" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1646" type="standard" depart="1787.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1647" type="standard" depart="1788.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1648" type="standard" depart="1792.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1649" type="standard" depart="1792.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1650" type="standard" depart="1792.81" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1651" type="standard" depart="1793.43" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1652" type="standard" depart="1794.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1653" type="standard" depart="1796.22" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1654" type="standard" depart="1797.34" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_1655" type="standard" depart="1797.35" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1656" type="standard" depart="1798.46" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1657" type="standard" depart="1798.60" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1658" type="standard" depart="1799.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1659" type="standard" depart="1799.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1660" type="standard" depart="1800.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1661" type="standard" depart="1800.32" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1662" type="standard" depart="1800.32" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1663" type="standard" depart="1800.64" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_1664" type="standard" depart="1800.64" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1665" type="standard" depart="1800.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1666" type="standard" depart="1801.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1667" type="standard" depart="1802.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1668" type="standard" depart="1805.30" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1669" type="standard" depart="1809.53" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1670" type="standard" depart="1810.26" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1671" type="standard" depart="1813.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1672" type="standard" depart="1817.26" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1673" type="standard" depart="1817.39" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1674" type="standard" depart="1817.39" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1675" type="standard" depart="1817.44" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1676" type="standard" depart="1817.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1677" type="standard" depart="1819.40" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1678" type="standard" depart="1822.95" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1679" type="standard" depart="1823.08" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1680" type="standard" depart="1824.55" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1681" type="standard" depart="1826.72" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_3 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1682" type="standard" depart="1827.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1683" type="standard" depart="1827.79" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1684" type="standard" depart="1828.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1685" type="standard" depart="1829.36" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1686" type="standard" depart="1832.04" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1687" type="standard" depart="1832.70" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_1688" type="standard" depart="1832.83" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_1689" type="standard" depart="1836.29" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1690" type="standard" depart="1836.30" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1691" type="standard" depart="1839.03" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1692" type="standard" depart="1840.95" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_1693" type="standard" depart="1840.99" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1694" type="standard" depart="1844.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1695" type="standard" depart="1845.08" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1696" type="standard" depart="1846.39" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1697" type="standard" depart="1850.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1698" type="standard" depart="1857.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_1699" type="standard" depart="1865.00" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_1700" type="standard" depart="1865.02" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1701" type="standard" depart="1865.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1702" type="standard" depart="1871.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1703" type="standard" depart="1871.31" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1704" type="standard" depart="1871.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1705" type="standard" depart="1873.33" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1706" type="standard" depart="1874.69" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1707" type="standard" depart="1874.99" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1708" type="standard" depart="1875.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1709" type="standard" depart="1876.40" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1710" type="standard" depart="1877.16" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1711" type="standard" depart="1879.35" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1712" type="standard" depart="1879.36" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1713" type="standard" depart="1882.28" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1714" type="standard" depart="1882.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1715" type="standard" depart="1883.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1716" type="standard" depart="1887.63" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1717" type="standard" depart="1888.27" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1718" type="standard" depart="1889.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1719" type="standard" depart="1890.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_1720" type="standard" depart="1890.88" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1721" type="standard" depart="1892.09" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_1722" type="standard" depart="1893.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1723" type="standard" depart="1897.69" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1724" type="standard" depart="1898.47" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1725" type="standard" depart="1898.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1726" type="standard" depart="1899.01" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1727" type="standard" depart="1899.92" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1728" type="standard" depart="1905.49" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1729" type="standard" depart="1905.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1730" type="standard" depart="1906.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1731" type="standard" depart="1911.98" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1732" type="standard" depart="1917.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1733" type="standard" depart="1917.39" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1734" type="standard" depart="1918.55" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1735" type="standard" depart="1919.09" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1736" type="standard" depart="1922.52" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1737" type="standard" depart="1922.94" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1738" type="standard" depart="1925.80" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1739" type="standard" depart="1926.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1740" type="standard" depart="1926.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1741" type="standard" depart="1929.89" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1742" type="standard" depart="1930.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1743" type="standard" depart="1930.30" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1744" type="standard" depart="1931.78" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1745" type="standard" depart="1931.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1746" type="standard" depart="1932.31" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_1747" type="standard" depart="1936.77" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1748" type="standard" depart="1937.88" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1749" type="standard" depart="1938.04" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1750" type="standard" depart="1939.22" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1751" type="standard" depart="1939.37" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1752" type="standard" depart="1940.59" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1753" type="standard" depart="1942.14" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1754" type="standard" depart="1944.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1755" type="standard" depart="1946.47" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1756" type="standard" depart="1948.50" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_1757" type="standard" depart="1950.31" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1758" type="standard" depart="1950.32" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1759" type="standard" depart="1951.11" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1760" type="standard" depart="1951.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1761" type="standard" depart="1951.33" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1762" type="standard" depart="1954.86" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1763" type="standard" depart="1955.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1764" type="standard" depart="1957.91" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1765" type="standard" depart="1958.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1766" type="standard" depart="1964.22" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1767" type="standard" depart="1964.34" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_1768" type="standard" depart="1970.07" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1769" type="standard" depart="1970.31" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1770" type="standard" depart="1970.31" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1771" type="standard" depart="1973.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1772" type="standard" depart="1974.09" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1773" type="standard" depart="1974.71" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1774" type="standard" depart="1976.52" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1775" type="standard" depart="1977.28" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1776" type="standard" depart="1978.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1777" type="standard" depart="1979.84" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1778" type="standard" depart="1981.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1779" type="standard" depart="1981.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1780" type="standard" depart="1981.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1781" type="standard" depart="1981.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1782" type="standard" depart="1981.61" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1783" type="standard" depart="1982.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1784" type="standard" depart="1982.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1785" type="standard" depart="1984.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1786" type="standard" depart="1985.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1787" type="standard" depart="1985.70" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1788" type="standard" depart="1985.74" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1789" type="standard" depart="1987.43" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1790" type="standard" depart="1989.26" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1791" type="standard" depart="2000.49" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1792" type="standard" depart="2001.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1793" type="standard" depart="2001.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1794" type="standard" depart="2002.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1795" type="standard" depart="2004.27" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1796" type="standard" depart="2005.17" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1797" type="standard" depart="2006.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1798" type="standard" depart="2009.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1799" type="standard" depart="2011.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1800" type="standard" depart="2011.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1801" type="standard" depart="2013.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1802" type="standard" depart="2016.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1803" type="standard" depart="2020.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1804" type="standard" depart="2024.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_1805" type="standard" depart="2027.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1806" type="standard" depart="2028.17" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1807" type="standard" depart="2028.21" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1808" type="standard" depart="2029.22" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1809" type="standard" depart="2029.31" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1810" type="standard" depart="2029.41" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1811" type="standard" depart="2029.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1812" type="standard" depart="2030.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1813" type="standard" depart="2030.61" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1814" type="standard" depart="2030.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1815" type="standard" depart="2031.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1816" type="standard" depart="2032.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1817" type="standard" depart="2033.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1818" type="standard" depart="2033.36" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1819" type="standard" depart="2033.43" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1820" type="standard" depart="2033.46" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1821" type="standard" depart="2033.92" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1822" type="standard" depart="2033.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1823" type="standard" depart="2034.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1824" type="standard" depart="2035.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1825" type="standard" depart="2035.81" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_1826" type="standard" depart="2035.85" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1827" type="standard" depart="2036.23" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1828" type="standard" depart="2037.38" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1829" type="standard" depart="2038.76" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1830" type="standard" depart="2038.80" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1831" type="standard" depart="2039.86" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1832" type="standard" depart="2040.35" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1833" type="standard" depart="2046.28" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1834" type="standard" depart="2046.48" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_1835" type="standard" depart="2048.22" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1836" type="standard" depart="2049.15" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1837" type="standard" depart="2051.38" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1838" type="standard" depart="2054.02" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1839" type="standard" depart="2059.67" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1840" type="standard" depart="2060.28" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1841" type="standard" depart="2060.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1842" type="standard" depart="2060.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1843" type="standard" depart="2060.96" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1844" type="standard" depart="2061.43" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_1845" type="standard" depart="2061.47" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_1846" type="standard" depart="2063.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1847" type="standard" depart="2063.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1848" type="standard" depart="2066.10" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1849" type="standard" depart="2067.04" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1850" type="standard" depart="2067.11" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1851" type="standard" depart="2070.58" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1852" type="standard" depart="2071.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1853" type="standard" depart="2071.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1854" type="standard" depart="2071.87" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1855" type="standard" depart="2072.08" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1856" type="standard" depart="2078.79" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1857" type="standard" depart="2078.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1858" type="standard" depart="2079.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1859" type="standard" depart="2079.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1860" type="standard" depart="2080.32" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_1861" type="standard" depart="2081.19" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1862" type="standard" depart="2081.85" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1863" type="standard" depart="2081.89" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1864" type="standard" depart="2081.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1865" type="standard" depart="2082.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1866" type="standard" depart="2082.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1867" type="standard" depart="2082.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1868" type="standard" depart="2089.44" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1869" type="standard" depart="2093.29" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1870" type="standard" depart="2093.44" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1871" type="standard" depart="2093.78" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_1872" type="standard" depart="2094.06" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_1873" type="standard" depart="2094.25" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1874" type="standard" depart="2094.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1875" type="standard" depart="2095.41" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1876" type="standard" depart="2095.45" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_1877" type="standard" depart="2095.50" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1878" type="standard" depart="2095.50" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1879" type="standard" depart="2095.62" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_1880" type="standard" depart="2095.97" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1881" type="standard" depart="2098.78" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1882" type="standard" depart="2098.84" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1883" type="standard" depart="2099.40" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1884" type="standard" depart="2099.40" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1885" type="standard" depart="2099.72" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1886" type="standard" depart="2099.87" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1887" type="standard" depart="2099.96" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1888" type="standard" depart="2100.00" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1889" type="standard" depart="2100.50" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1890" type="standard" depart="2101.22" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1891" type="standard" depart="2101.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1892" type="standard" depart="2104.22" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1893" type="standard" depart="2105.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1894" type="standard" depart="2105.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1895" type="standard" depart="2106.33" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1896" type="standard" depart="2106.77" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1897" type="standard" depart="2106.77" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1898" type="standard" depart="2107.65" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1899" type="standard" depart="2107.66" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1900" type="standard" depart="2109.52" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1901" type="standard" depart="2109.68" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1902" type="standard" depart="2110.09" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1903" type="standard" depart="2110.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1904" type="standard" depart="2111.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_1905" type="standard" depart="2111.84" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1906" type="standard" depart="2112.06" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_1907" type="standard" depart="2113.03" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1908" type="standard" depart="2117.98" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1909" type="standard" depart="2118.43" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1910" type="standard" depart="2120.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1911" type="standard" depart="2124.18" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1912" type="standard" depart="2124.38" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1913" type="standard" depart="2124.38" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1914" type="standard" depart="2124.41" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1915" type="standard" depart="2127.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1916" type="standard" depart="2129.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1917" type="standard" depart="2129.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_2 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1918" type="standard" depart="2129.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1919" type="standard" depart="2129.94" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1920" type="standard" depart="2130.87" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1921" type="standard" depart="2131.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_1922" type="standard" depart="2133.67" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1923" type="standard" depart="2134.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1924" type="standard" depart="2145.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1925" type="standard" depart="2147.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1926" type="standard" depart="2150.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1927" type="standard" depart="2150.81" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1928" type="standard" depart="2150.82" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1929" type="standard" depart="2150.96" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1930" type="standard" depart="2151.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1931" type="standard" depart="2152.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_1932" type="standard" depart="2152.48" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1933" type="standard" depart="2152.67" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1934" type="standard" depart="2153.46" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1935" type="standard" depart="2153.47" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1936" type="standard" depart="2153.65" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_1937" type="standard" depart="2153.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1938" type="standard" depart="2153.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1939" type="standard" depart="2153.87" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1940" type="standard" depart="2154.42" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1941" type="standard" depart="2154.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_1942" type="standard" depart="2154.81" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_1943" type="standard" depart="2156.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1944" type="standard" depart="2157.82" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1945" type="standard" depart="2158.49" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1946" type="standard" depart="2158.49" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_1947" type="standard" depart="2158.53" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_1948" type="standard" depart="2159.36" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1949" type="standard" depart="2160.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1950" type="standard" depart="2164.01" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1951" type="standard" depart="2164.42" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1952" type="standard" depart="2166.05" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_1953" type="standard" depart="2168.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_1954" type="standard" depart="2169.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_1 road_1_2_2"/></vehicle>
  <vehicle id="flow_1955" type="standard" depart="2169.74" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1956" type="standard" depart="2173.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1957" type="standard" depart="2173.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_1958" type="standard" depart="2173.20" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_1959" type="standard" depart="2173.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1960" type="standard" depart="2173.51" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1961" type="standard" depart="2173.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1962" type="standard" depart="2174.08" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1963" type="standard" depart="2174.40" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_1964" type="standard" depart="2175.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1965" type="standard" depart="2183.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1966" type="standard" depart="2183.96" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_1967" type="standard" depart="2184.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1968" type="standard" depart="2186.81" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1969" type="standard" depart="2187.50" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1970" type="standard" depart="2188.06" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1971" type="standard" depart="2192.87" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_1972" type="standard" depart="2197.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_1973" type="standard" depart="2201.75" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1974" type="standard" depart="2202.22" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_1975" type="standard" depart="2203.34" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1976" type="standard" depart="2203.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1977" type="standard" depart="2206.11" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1978" type="standard" depart="2207.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_1979" type="standard" depart="2207.39" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1980" type="standard" depart="2207.46" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1981" type="standard" depart="2208.09" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1982" type="standard" depart="2208.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_1983" type="standard" depart="2210.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1984" type="standard" depart="2210.97" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1985" type="standard" depart="2212.91" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1986" type="standard" depart="2214.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_1987" type="standard" depart="2215.81" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_1988" type="standard" depart="2215.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_1989" type="standard" depart="2218.04" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1990" type="standard" depart="2218.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_1991" type="standard" depart="2219.03" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_1992" type="standard" depart="2220.94" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_1993" type="standard" depart="2221.05" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_1994" type="standard" depart="2221.24" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_1995" type="standard" depart="2223.14" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_1996" type="standard" depart="2223.49" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_1997" type="standard" depart="2223.96" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_1998" type="standard" depart="2225.19" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_1999" type="standard" depart="2225.26" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2000" type="standard" depart="2225.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2001" type="standard" depart="2226.20" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2002" type="standard" depart="2226.33" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2003" type="standard" depart="2226.58" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2004" type="standard" depart="2226.58" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2005" type="standard" depart="2227.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2006" type="standard" depart="2237.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2007" type="standard" depart="2237.93" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2008" type="standard" depart="2239.12" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2009" type="standard" depart="2240.61" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2010" type="standard" depart="2240.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2011" type="standard" depart="2242.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2012" type="standard" depart="2251.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2013" type="standard" depart="2253.15" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2014" type="standard" depart="2253.57" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2015" type="standard" depart="2254.89" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2016" type="standard" depart="2256.70" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2017" type="standard" depart="2258.50" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_2018" type="standard" depart="2260.70" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2019" type="standard" depart="2263.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2020" type="standard" depart="2264.74" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2021" type="standard" depart="2269.89" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2022" type="standard" depart="2275.71" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2023" type="standard" depart="2276.14" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2024" type="standard" depart="2276.50" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2025" type="standard" depart="2277.06" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2026" type="standard" depart="2278.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2027" type="standard" depart="2279.50" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2028" type="standard" depart="2280.19" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_2029" type="standard" depart="2284.23" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2030" type="standard" depart="2284.61" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2031" type="standard" depart="2284.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2032" type="standard" depart="2286.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2033" type="standard" depart="2287.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2034" type="standard" depart="2291.20" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2035" type="standard" depart="2293.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2036" type="standard" depart="2293.75" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2037" type="standard" depart="2298.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2038" type="standard" depart="2298.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2039" type="standard" depart="2299.10" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2040" type="standard" depart="2301.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2041" type="standard" depart="2301.11" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2042" type="standard" depart="2301.70" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2043" type="standard" depart="2305.13" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2044" type="standard" depart="2308.60" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2045" type="standard" depart="2312.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2046" type="standard" depart="2314.04" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2047" type="standard" depart="2316.74" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2048" type="standard" depart="2319.08" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2049" type="standard" depart="2320.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2050" type="standard" depart="2324.05" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2051" type="standard" depart="2324.09" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2052" type="standard" depart="2324.32" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2053" type="standard" depart="2325.19" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2054" type="standard" depart="2326.03" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2055" type="standard" depart="2328.13" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2056" type="standard" depart="2329.12" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2057" type="standard" depart="2329.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2058" type="standard" depart="2331.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2059" type="standard" depart="2334.00" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2060" type="standard" depart="2334.62" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2061" type="standard" depart="2335.14" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2062" type="standard" depart="2338.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2063" type="standard" depart="2340.15" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2064" type="standard" depart="2345.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2065" type="standard" depart="2348.55" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2066" type="standard" depart="2349.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2067" type="standard" depart="2355.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2068" type="standard" depart="2355.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2069" type="standard" depart="2358.25" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2070" type="standard" depart="2360.71" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2071" type="standard" depart="2362.46" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2072" type="standard" depart="2365.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2073" type="standard" depart="2366.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2074" type="standard" depart="2366.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2075" type="standard" depart="2366.36" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2076" type="standard" depart="2367.56" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2077" type="standard" depart="2368.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2078" type="standard" depart="2368.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2079" type="standard" depart="2373.75" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2080" type="standard" depart="2375.76" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2081" type="standard" depart="2376.10" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2082" type="standard" depart="2377.16" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2083" type="standard" depart="2377.31" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2084" type="standard" depart="2378.18" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2085" type="standard" depart="2379.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2086" type="standard" depart="2379.85" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2087" type="standard" depart="2380.85" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2088" type="standard" depart="2381.83" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2089" type="standard" depart="2382.35" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2090" type="standard" depart="2383.89" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2091" type="standard" depart="2384.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2092" type="standard" depart="2384.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2093" type="standard" depart="2387.38" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2094" type="standard" depart="2388.73" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2095" type="standard" depart="2390.83" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2096" type="standard" depart="2391.22" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2097" type="standard" depart="2392.21" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2098" type="standard" depart="2395.52" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2099" type="standard" depart="2395.60" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2100" type="standard" depart="2395.81" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2101" type="standard" depart="2396.88" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2102" type="standard" depart="2396.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2103" type="standard" depart="2399.51" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2104" type="standard" depart="2399.82" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2105" type="standard" depart="2399.85" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2106" type="standard" depart="2400.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2107" type="standard" depart="2400.13" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2108" type="standard" depart="2400.17" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2109" type="standard" depart="2400.47" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2110" type="standard" depart="2400.66" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2111" type="standard" depart="2400.76" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2112" type="standard" depart="2401.24" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2113" type="standard" depart="2401.31" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2114" type="standard" depart="2401.38" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2115" type="standard" depart="2401.42" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2116" type="standard" depart="2404.43" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2117" type="standard" depart="2404.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2118" type="standard" depart="2404.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2119" type="standard" depart="2405.03" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2120" type="standard" depart="2405.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2121" type="standard" depart="2405.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2122" type="standard" depart="2406.30" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2123" type="standard" depart="2406.81" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2124" type="standard" depart="2408.61" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2125" type="standard" depart="2409.32" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2126" type="standard" depart="2411.05" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2127" type="standard" depart="2411.75" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2128" type="standard" depart="2412.12" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2129" type="standard" depart="2412.29" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2130" type="standard" depart="2412.70" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_2 road_3_4_1"/></vehicle>
  <vehicle id="flow_2131" type="standard" depart="2413.57" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2132" type="standard" depart="2413.61" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2133" type="standard" depart="2414.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2134" type="standard" depart="2414.98" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2135" type="standard" depart="2417.06" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2136" type="standard" depart="2417.45" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2137" type="standard" depart="2417.66" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2138" type="standard" depart="2417.66" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2139" type="standard" depart="2418.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2140" type="standard" depart="2418.49" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_2141" type="standard" depart="2418.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2142" type="standard" depart="2419.29" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2143" type="standard" depart="2420.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2144" type="standard" depart="2422.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2145" type="standard" depart="2422.37" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2146" type="standard" depart="2423.45" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2147" type="standard" depart="2425.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2148" type="standard" depart="2427.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2149" type="standard" depart="2427.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2150" type="standard" depart="2437.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2151" type="standard" depart="2437.02" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2152" type="standard" depart="2437.35" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2153" type="standard" depart="2438.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2154" type="standard" depart="2440.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2155" type="standard" depart="2443.27" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2156" type="standard" depart="2444.94" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_2157" type="standard" depart="2444.97" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2158" type="standard" depart="2445.07" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2159" type="standard" depart="2445.46" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2160" type="standard" depart="2446.34" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2161" type="standard" depart="2447.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2162" type="standard" depart="2449.95" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2163" type="standard" depart="2451.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2164" type="standard" depart="2451.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2165" type="standard" depart="2451.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2166" type="standard" depart="2452.08" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2167" type="standard" depart="2452.22" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2168" type="standard" depart="2452.66" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2169" type="standard" depart="2453.32" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2170" type="standard" depart="2453.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2171" type="standard" depart="2455.51" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2172" type="standard" depart="2458.30" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2173" type="standard" depart="2458.36" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2174" type="standard" depart="2458.67" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2175" type="standard" depart="2458.67" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2176" type="standard" depart="2458.99" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2177" type="standard" depart="2459.06" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2178" type="standard" depart="2464.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2179" type="standard" depart="2466.40" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2180" type="standard" depart="2472.01" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2181" type="standard" depart="2473.98" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2182" type="standard" depart="2475.42" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_2183" type="standard" depart="2476.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2184" type="standard" depart="2485.49" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2185" type="standard" depart="2488.83" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2186" type="standard" depart="2488.83" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2187" type="standard" depart="2489.51" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2188" type="standard" depart="2491.39" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2189" type="standard" depart="2492.31" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_2190" type="standard" depart="2493.57" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2191" type="standard" depart="2494.87" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2192" type="standard" depart="2494.88" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2193" type="standard" depart="2499.84" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2194" type="standard" depart="2500.20" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2195" type="standard" depart="2501.95" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2196" type="standard" depart="2501.97" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2197" type="standard" depart="2504.30" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2198" type="standard" depart="2504.90" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2199" type="standard" depart="2505.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2200" type="standard" depart="2506.56" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2201" type="standard" depart="2508.72" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2202" type="standard" depart="2509.92" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2203" type="standard" depart="2510.49" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_2204" type="standard" depart="2510.58" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2205" type="standard" depart="2511.43" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2206" type="standard" depart="2513.31" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2207" type="standard" depart="2515.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2208" type="standard" depart="2515.02" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2209" type="standard" depart="2515.10" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2210" type="standard" depart="2515.51" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2211" type="standard" depart="2515.97" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2212" type="standard" depart="2520.78" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2213" type="standard" depart="2521.71" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2214" type="standard" depart="2522.55" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2215" type="standard" depart="2526.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2216" type="standard" depart="2530.65" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2217" type="standard" depart="2531.16" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2218" type="standard" depart="2531.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2219" type="standard" depart="2531.28" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2220" type="standard" depart="2532.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2221" type="standard" depart="2534.01" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2222" type="standard" depart="2534.17" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2223" type="standard" depart="2534.80" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2224" type="standard" depart="2535.21" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_2225" type="standard" depart="2535.70" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2226" type="standard" depart="2540.12" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2227" type="standard" depart="2540.57" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_2228" type="standard" depart="2542.81" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2229" type="standard" depart="2544.01" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2230" type="standard" depart="2544.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2231" type="standard" depart="2544.47" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2232" type="standard" depart="2546.34" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2233" type="standard" depart="2546.88" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2234" type="standard" depart="2548.49" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2235" type="standard" depart="2552.59" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2236" type="standard" depart="2552.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2237" type="standard" depart="2552.75" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2238" type="standard" depart="2553.54" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2239" type="standard" depart="2553.81" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2240" type="standard" depart="2553.92" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_2241" type="standard" depart="2554.55" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2242" type="standard" depart="2554.95" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2243" type="standard" depart="2555.52" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2244" type="standard" depart="2561.47" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2245" type="standard" depart="2563.13" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2246" type="standard" depart="2564.31" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2247" type="standard" depart="2564.46" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2248" type="standard" depart="2565.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2249" type="standard" depart="2565.58" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2250" type="standard" depart="2565.93" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2251" type="standard" depart="2566.89" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2252" type="standard" depart="2567.17" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2253" type="standard" depart="2567.20" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2254" type="standard" depart="2567.31" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2255" type="standard" depart="2568.67" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2256" type="standard" depart="2568.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2257" type="standard" depart="2569.03" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_1"/></vehicle>
  <vehicle id="flow_2258" type="standard" depart="2570.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2259" type="standard" depart="2570.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2260" type="standard" depart="2572.55" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2261" type="standard" depart="2573.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2262" type="standard" depart="2574.53" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2263" type="standard" depart="2575.11" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2264" type="standard" depart="2575.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2265" type="standard" depart="2575.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2266" type="standard" depart="2576.16" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2267" type="standard" depart="2576.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2268" type="standard" depart="2577.31" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2269" type="standard" depart="2582.91" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2270" type="standard" depart="2584.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2271" type="standard" depart="2585.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2272" type="standard" depart="2590.37" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2273" type="standard" depart="2603.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2274" type="standard" depart="2605.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2275" type="standard" depart="2605.99" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2276" type="standard" depart="2606.32" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2277" type="standard" depart="2606.34" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2278" type="standard" depart="2606.50" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2279" type="standard" depart="2606.60" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2280" type="standard" depart="2606.70" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2281" type="standard" depart="2606.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2282" type="standard" depart="2608.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2283" type="standard" depart="2609.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2284" type="standard" depart="2609.28" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2285" type="standard" depart="2612.49" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2286" type="standard" depart="2612.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2287" type="standard" depart="2615.19" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2288" type="standard" depart="2616.27" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2289" type="standard" depart="2624.15" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2290" type="standard" depart="2624.27" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2291" type="standard" depart="2629.63" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2292" type="standard" depart="2629.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2293" type="standard" depart="2631.12" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2294" type="standard" depart="2633.50" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2295" type="standard" depart="2634.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2296" type="standard" depart="2634.77" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2297" type="standard" depart="2634.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2298" type="standard" depart="2638.83" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2299" type="standard" depart="2639.74" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2300" type="standard" depart="2640.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2301" type="standard" depart="2645.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2302" type="standard" depart="2645.30" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2303" type="standard" depart="2646.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2304" type="standard" depart="2646.14" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2305" type="standard" depart="2648.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2306" type="standard" depart="2649.05" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2307" type="standard" depart="2650.06" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2308" type="standard" depart="2650.18" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2309" type="standard" depart="2650.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2310" type="standard" depart="2653.32" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2311" type="standard" depart="2653.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2312" type="standard" depart="2653.56" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2313" type="standard" depart="2653.56" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2314" type="standard" depart="2653.56" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2315" type="standard" depart="2656.43" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2316" type="standard" depart="2656.89" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2317" type="standard" depart="2656.92" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2318" type="standard" depart="2657.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2319" type="standard" depart="2658.58" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2320" type="standard" depart="2658.66" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2321" type="standard" depart="2659.39" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2322" type="standard" depart="2667.37" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_2323" type="standard" depart="2667.38" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2324" type="standard" depart="2667.41" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2325" type="standard" depart="2672.89" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2326" type="standard" depart="2674.39" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2327" type="standard" depart="2675.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2328" type="standard" depart="2677.75" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2329" type="standard" depart="2677.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2330" type="standard" depart="2679.53" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2331" type="standard" depart="2681.80" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2332" type="standard" depart="2689.89" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_2333" type="standard" depart="2691.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2334" type="standard" depart="2695.07" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2335" type="standard" depart="2695.13" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2336" type="standard" depart="2696.24" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2337" type="standard" depart="2697.12" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_3"/></vehicle>
  <vehicle id="flow_2338" type="standard" depart="2697.94" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2339" type="standard" depart="2698.25" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2340" type="standard" depart="2698.52" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_0"/></vehicle>
  <vehicle id="flow_2341" type="standard" depart="2698.62" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2342" type="standard" depart="2699.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2343" type="standard" depart="2699.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2344" type="standard" depart="2699.59" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2345" type="standard" depart="2699.62" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2346" type="standard" depart="2700.00" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2347" type="standard" depart="2700.01" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2348" type="standard" depart="2700.64" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2349" type="standard" depart="2710.57" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2350" type="standard" depart="2711.50" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2351" type="standard" depart="2711.64" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2352" type="standard" depart="2712.10" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2353" type="standard" depart="2712.18" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2354" type="standard" depart="2713.00" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_3"/></vehicle>
  <vehicle id="flow_2355" type="standard" depart="2713.31" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2356" type="standard" depart="2713.33" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2357" type="standard" depart="2713.34" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2358" type="standard" depart="2715.08" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2359" type="standard" depart="2715.41" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2360" type="standard" depart="2716.01" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2361" type="standard" depart="2716.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2362" type="standard" depart="2718.64" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2363" type="standard" depart="2722.35" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2364" type="standard" depart="2723.22" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2365" type="standard" depart="2726.09" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2366" type="standard" depart="2726.62" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2367" type="standard" depart="2727.04" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2368" type="standard" depart="2727.12" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2369" type="standard" depart="2727.17" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2370" type="standard" depart="2727.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2371" type="standard" depart="2729.11" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2372" type="standard" depart="2731.08" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2373" type="standard" depart="2731.92" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2374" type="standard" depart="2732.41" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_2375" type="standard" depart="2732.42" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2376" type="standard" depart="2733.99" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2377" type="standard" depart="2734.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2378" type="standard" depart="2734.55" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2379" type="standard" depart="2734.56" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2380" type="standard" depart="2734.72" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2381" type="standard" depart="2734.75" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2382" type="standard" depart="2734.75" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2383" type="standard" depart="2736.72" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2384" type="standard" depart="2737.53" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2385" type="standard" depart="2737.75" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2386" type="standard" depart="2738.84" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2387" type="standard" depart="2739.08" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2388" type="standard" depart="2740.82" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2389" type="standard" depart="2747.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2390" type="standard" depart="2748.63" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2391" type="standard" depart="2749.34" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2392" type="standard" depart="2756.85" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2393" type="standard" depart="2756.92" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2394" type="standard" depart="2763.18" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2395" type="standard" depart="2764.82" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2396" type="standard" depart="2766.01" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_2397" type="standard" depart="2767.79" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2398" type="standard" depart="2767.80" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2399" type="standard" depart="2772.79" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2400" type="standard" depart="2773.47" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2401" type="standard" depart="2775.82" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2402" type="standard" depart="2779.66" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_2403" type="standard" depart="2782.76" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2404" type="standard" depart="2785.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2405" type="standard" depart="2786.84" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2406" type="standard" depart="2788.24" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2407" type="standard" depart="2788.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2408" type="standard" depart="2789.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2409" type="standard" depart="2789.08" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2410" type="standard" depart="2790.22" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_1 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_2411" type="standard" depart="2790.23" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2412" type="standard" depart="2791.30" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2413" type="standard" depart="2791.41" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2414" type="standard" depart="2791.77" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_2415" type="standard" depart="2792.33" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2416" type="standard" depart="2792.46" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2417" type="standard" depart="2795.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2418" type="standard" depart="2797.28" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2419" type="standard" depart="2798.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2420" type="standard" depart="2799.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2421" type="standard" depart="2799.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2422" type="standard" depart="2799.61" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2423" type="standard" depart="2799.61" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2424" type="standard" depart="2799.62" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2425" type="standard" depart="2800.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2426" type="standard" depart="2804.64" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2427" type="standard" depart="2804.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2428" type="standard" depart="2804.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2429" type="standard" depart="2805.75" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_2430" type="standard" depart="2806.62" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2431" type="standard" depart="2807.16" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2432" type="standard" depart="2808.24" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2433" type="standard" depart="2809.35" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2434" type="standard" depart="2810.30" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2435" type="standard" depart="2810.47" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2436" type="standard" depart="2812.40" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2437" type="standard" depart="2813.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2438" type="standard" depart="2814.38" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2439" type="standard" depart="2817.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2440" type="standard" depart="2817.67" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2441" type="standard" depart="2818.02" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2442" type="standard" depart="2819.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2443" type="standard" depart="2819.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2444" type="standard" depart="2820.02" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2445" type="standard" depart="2823.87" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2446" type="standard" depart="2824.15" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2447" type="standard" depart="2824.21" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2448" type="standard" depart="2829.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2449" type="standard" depart="2830.72" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2450" type="standard" depart="2831.75" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2451" type="standard" depart="2832.13" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2452" type="standard" depart="2837.94" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2453" type="standard" depart="2840.80" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2454" type="standard" depart="2849.45" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2455" type="standard" depart="2849.94" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2456" type="standard" depart="2852.00" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2457" type="standard" depart="2852.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2458" type="standard" depart="2852.62" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2459" type="standard" depart="2852.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2460" type="standard" depart="2853.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2461" type="standard" depart="2854.58" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_2 road_2_1_3"/></vehicle>
  <vehicle id="flow_2462" type="standard" depart="2855.64" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2463" type="standard" depart="2857.90" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2464" type="standard" depart="2858.69" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2465" type="standard" depart="2866.27" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2466" type="standard" depart="2866.84" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2467" type="standard" depart="2866.84" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2468" type="standard" depart="2871.97" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2469" type="standard" depart="2872.84" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2470" type="standard" depart="2873.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2471" type="standard" depart="2879.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2472" type="standard" depart="2880.93" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2473" type="standard" depart="2882.49" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2474" type="standard" depart="2884.42" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2475" type="standard" depart="2886.41" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2476" type="standard" depart="2886.60" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_2477" type="standard" depart="2886.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2478" type="standard" depart="2887.46" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2479" type="standard" depart="2887.97" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2480" type="standard" depart="2890.13" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2481" type="standard" depart="2890.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2482" type="standard" depart="2891.72" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2483" type="standard" depart="2892.45" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2484" type="standard" depart="2892.68" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_2485" type="standard" depart="2896.53" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2486" type="standard" depart="2896.71" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2487" type="standard" depart="2898.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2488" type="standard" depart="2898.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2489" type="standard" depart="2899.13" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2490" type="standard" depart="2899.53" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2491" type="standard" depart="2903.62" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2492" type="standard" depart="2903.79" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_2493" type="standard" depart="2910.98" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2494" type="standard" depart="2913.95" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2495" type="standard" depart="2914.16" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2496" type="standard" depart="2919.14" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2497" type="standard" depart="2920.93" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2498" type="standard" depart="2920.99" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2499" type="standard" depart="2923.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2500" type="standard" depart="2923.40" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2501" type="standard" depart="2923.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2502" type="standard" depart="2923.99" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2503" type="standard" depart="2934.63" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2504" type="standard" depart="2935.28" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2505" type="standard" depart="2944.79" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2506" type="standard" depart="2946.28" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2507" type="standard" depart="2946.44" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2508" type="standard" depart="2946.47" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2509" type="standard" depart="2946.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2510" type="standard" depart="2946.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2511" type="standard" depart="2949.06" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2512" type="standard" depart="2949.27" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2513" type="standard" depart="2949.44" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2514" type="standard" depart="2951.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2515" type="standard" depart="2952.45" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2516" type="standard" depart="2952.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2517" type="standard" depart="2952.73" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2518" type="standard" depart="2954.15" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2519" type="standard" depart="2957.43" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2520" type="standard" depart="2957.43" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2521" type="standard" depart="2957.52" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2522" type="standard" depart="2957.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2523" type="standard" depart="2957.64" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2524" type="standard" depart="2958.09" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2525" type="standard" depart="2958.86" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2526" type="standard" depart="2966.34" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2527" type="standard" depart="2968.11" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2528" type="standard" depart="2971.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2529" type="standard" depart="2972.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2530" type="standard" depart="2972.80" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2531" type="standard" depart="2974.25" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2532" type="standard" depart="2980.32" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2533" type="standard" depart="2981.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2534" type="standard" depart="2983.75" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2535" type="standard" depart="2983.83" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2536" type="standard" depart="2985.97" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2537" type="standard" depart="2986.60" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2538" type="standard" depart="2986.63" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2539" type="standard" depart="2987.38" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2540" type="standard" depart="2988.27" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2541" type="standard" depart="2989.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2542" type="standard" depart="2989.91" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2543" type="standard" depart="2990.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2544" type="standard" depart="2991.19" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2545" type="standard" depart="2991.37" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2546" type="standard" depart="2991.89" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2547" type="standard" depart="2994.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_1"/></vehicle>
  <vehicle id="flow_2548" type="standard" depart="2994.94" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2549" type="standard" depart="2995.40" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2550" type="standard" depart="2995.59" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2551" type="standard" depart="2997.36" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2552" type="standard" depart="2998.01" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2553" type="standard" depart="2998.13" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2554" type="standard" depart="2998.92" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2555" type="standard" depart="2999.24" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2556" type="standard" depart="2999.68" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2557" type="standard" depart="2999.98" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_2558" type="standard" depart="3000.00" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2559" type="standard" depart="3000.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2560" type="standard" depart="3000.08" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2561" type="standard" depart="3000.12" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2562" type="standard" depart="3000.37" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2563" type="standard" depart="3000.80" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2564" type="standard" depart="3001.25" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2565" type="standard" depart="3002.20" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2566" type="standard" depart="3002.52" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2567" type="standard" depart="3002.58" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2568" type="standard" depart="3002.80" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2569" type="standard" depart="3002.81" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2570" type="standard" depart="3002.84" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2571" type="standard" depart="3004.30" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2572" type="standard" depart="3004.70" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2573" type="standard" depart="3004.76" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2574" type="standard" depart="3005.40" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2575" type="standard" depart="3008.68" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2576" type="standard" depart="3010.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2577" type="standard" depart="3010.12" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2578" type="standard" depart="3011.32" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2579" type="standard" depart="3014.54" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2580" type="standard" depart="3014.88" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2581" type="standard" depart="3017.18" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2582" type="standard" depart="3018.03" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2583" type="standard" depart="3019.23" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2584" type="standard" depart="3019.53" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2585" type="standard" depart="3019.54" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2586" type="standard" depart="3019.72" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2587" type="standard" depart="3019.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2588" type="standard" depart="3022.78" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2589" type="standard" depart="3024.21" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2590" type="standard" depart="3024.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2591" type="standard" depart="3024.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2592" type="standard" depart="3026.01" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2593" type="standard" depart="3026.91" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_2594" type="standard" depart="3029.49" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2595" type="standard" depart="3030.98" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2596" type="standard" depart="3033.70" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2597" type="standard" depart="3034.94" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2598" type="standard" depart="3035.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2599" type="standard" depart="3035.90" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2600" type="standard" depart="3041.73" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2601" type="standard" depart="3041.86" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2602" type="standard" depart="3044.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2603" type="standard" depart="3044.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2604" type="standard" depart="3045.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2605" type="standard" depart="3048.68" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2606" type="standard" depart="3049.76" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2607" type="standard" depart="3051.15" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2608" type="standard" depart="3052.14" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2609" type="standard" depart="3054.17" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2610" type="standard" depart="3060.04" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2611" type="standard" depart="3060.14" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2612" type="standard" depart="3063.76" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2613" type="standard" depart="3064.47" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2614" type="standard" depart="3067.55" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2615" type="standard" depart="3073.24" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2616" type="standard" depart="3075.81" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2617" type="standard" depart="3075.82" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2618" type="standard" depart="3076.57" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2619" type="standard" depart="3076.63" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2620" type="standard" depart="3081.55" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2621" type="standard" depart="3086.96" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2622" type="standard" depart="3090.54" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2623" type="standard" depart="3092.39" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2624" type="standard" depart="3092.65" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2625" type="standard" depart="3095.10" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2626" type="standard" depart="3095.26" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2627" type="standard" depart="3095.41" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2628" type="standard" depart="3096.21" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2629" type="standard" depart="3101.58" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2630" type="standard" depart="3101.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2631" type="standard" depart="3101.92" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2632" type="standard" depart="3102.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2633" type="standard" depart="3102.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2634" type="standard" depart="3103.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2635" type="standard" depart="3103.75" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2636" type="standard" depart="3104.13" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2637" type="standard" depart="3105.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2638" type="standard" depart="3105.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2639" type="standard" depart="3106.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2640" type="standard" depart="3110.38" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_1"/></vehicle>
  <vehicle id="flow_2641" type="standard" depart="3110.41" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2642" type="standard" depart="3110.88" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2643" type="standard" depart="3111.48" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2644" type="standard" depart="3111.81" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2645" type="standard" depart="3113.13" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2646" type="standard" depart="3113.27" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2647" type="standard" depart="3117.96" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2648" type="standard" depart="3120.51" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2649" type="standard" depart="3120.66" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2650" type="standard" depart="3120.76" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_2651" type="standard" depart="3120.98" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2652" type="standard" depart="3121.12" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2653" type="standard" depart="3122.00" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2654" type="standard" depart="3123.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2655" type="standard" depart="3123.48" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2656" type="standard" depart="3125.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2657" type="standard" depart="3125.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2658" type="standard" depart="3125.83" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2659" type="standard" depart="3126.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2660" type="standard" depart="3133.36" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2661" type="standard" depart="3137.82" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2662" type="standard" depart="3140.57" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2663" type="standard" depart="3141.14" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2664" type="standard" depart="3142.45" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2665" type="standard" depart="3145.78" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2666" type="standard" depart="3149.82" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2667" type="standard" depart="3155.20" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2668" type="standard" depart="3158.84" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2669" type="standard" depart="3164.06" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2670" type="standard" depart="3164.28" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2671" type="standard" depart="3164.29" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2672" type="standard" depart="3166.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2673" type="standard" depart="3166.73" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2674" type="standard" depart="3167.10" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2675" type="standard" depart="3167.12" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2676" type="standard" depart="3169.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2677" type="standard" depart="3169.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2678" type="standard" depart="3174.68" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2679" type="standard" depart="3179.21" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2680" type="standard" depart="3186.14" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2681" type="standard" depart="3186.16" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2682" type="standard" depart="3186.19" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2683" type="standard" depart="3186.31" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2684" type="standard" depart="3186.33" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2685" type="standard" depart="3187.78" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2686" type="standard" depart="3188.31" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2687" type="standard" depart="3189.92" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2688" type="standard" depart="3190.37" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2689" type="standard" depart="3192.23" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2690" type="standard" depart="3198.15" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2691" type="standard" depart="3201.16" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_0 road_4_1_1 road_4_2_1 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2692" type="standard" depart="3202.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2693" type="standard" depart="3203.45" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2694" type="standard" depart="3203.62" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2695" type="standard" depart="3203.63" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2696" type="standard" depart="3204.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2697" type="standard" depart="3206.37" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2698" type="standard" depart="3207.02" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2699" type="standard" depart="3211.03" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2700" type="standard" depart="3217.20" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2701" type="standard" depart="3217.46" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2702" type="standard" depart="3218.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2703" type="standard" depart="3220.93" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2704" type="standard" depart="3221.23" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2705" type="standard" depart="3221.39" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2706" type="standard" depart="3221.46" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2707" type="standard" depart="3222.89" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2708" type="standard" depart="3223.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2709" type="standard" depart="3223.55" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_2710" type="standard" depart="3225.30" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2711" type="standard" depart="3226.10" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2712" type="standard" depart="3226.16" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2713" type="standard" depart="3228.59" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2714" type="standard" depart="3228.82" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2715" type="standard" depart="3229.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2716" type="standard" depart="3229.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2717" type="standard" depart="3229.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2718" type="standard" depart="3229.81" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2719" type="standard" depart="3233.03" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2720" type="standard" depart="3234.44" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2721" type="standard" depart="3239.24" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2722" type="standard" depart="3244.18" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2723" type="standard" depart="3248.70" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2724" type="standard" depart="3250.54" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2725" type="standard" depart="3250.86" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2726" type="standard" depart="3252.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2727" type="standard" depart="3253.13" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2728" type="standard" depart="3253.79" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2729" type="standard" depart="3253.80" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2730" type="standard" depart="3255.41" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2731" type="standard" depart="3256.85" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2732" type="standard" depart="3256.99" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2733" type="standard" depart="3258.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2734" type="standard" depart="3258.97" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2735" type="standard" depart="3259.15" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2736" type="standard" depart="3264.34" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2737" type="standard" depart="3264.36" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2738" type="standard" depart="3267.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2739" type="standard" depart="3268.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2740" type="standard" depart="3268.76" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2741" type="standard" depart="3268.91" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2742" type="standard" depart="3268.91" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2743" type="standard" depart="3274.25" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2744" type="standard" depart="3275.38" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2745" type="standard" depart="3275.58" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2746" type="standard" depart="3276.09" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2747" type="standard" depart="3276.33" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2748" type="standard" depart="3277.47" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2749" type="standard" depart="3278.78" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2750" type="standard" depart="3288.56" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2751" type="standard" depart="3289.21" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2752" type="standard" depart="3289.30" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2753" type="standard" depart="3291.58" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2754" type="standard" depart="3292.26" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2755" type="standard" depart="3292.28" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2756" type="standard" depart="3292.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2757" type="standard" depart="3294.47" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2758" type="standard" depart="3294.56" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2759" type="standard" depart="3295.57" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2760" type="standard" depart="3296.18" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2761" type="standard" depart="3297.16" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2762" type="standard" depart="3297.22" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2763" type="standard" depart="3298.80" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2764" type="standard" depart="3298.80" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2765" type="standard" depart="3298.97" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2766" type="standard" depart="3299.04" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2767" type="standard" depart="3299.31" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2768" type="standard" depart="3299.74" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2769" type="standard" depart="3299.91" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_2770" type="standard" depart="3300.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2771" type="standard" depart="3300.86" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2772" type="standard" depart="3301.14" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2773" type="standard" depart="3301.26" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2774" type="standard" depart="3301.91" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2775" type="standard" depart="3303.08" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2776" type="standard" depart="3306.90" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2777" type="standard" depart="3308.48" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2778" type="standard" depart="3309.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2779" type="standard" depart="3310.41" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2780" type="standard" depart="3310.43" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2781" type="standard" depart="3310.53" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2782" type="standard" depart="3313.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2783" type="standard" depart="3317.26" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2784" type="standard" depart="3319.26" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2785" type="standard" depart="3321.17" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_2786" type="standard" depart="3322.72" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2787" type="standard" depart="3322.84" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2788" type="standard" depart="3322.93" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_0 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2789" type="standard" depart="3323.57" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2790" type="standard" depart="3325.00" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2791" type="standard" depart="3325.12" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2792" type="standard" depart="3325.32" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2793" type="standard" depart="3325.34" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2794" type="standard" depart="3325.71" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2795" type="standard" depart="3326.41" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2796" type="standard" depart="3326.69" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2797" type="standard" depart="3326.73" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2798" type="standard" depart="3327.16" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2799" type="standard" depart="3328.34" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_0 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2800" type="standard" depart="3333.44" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2801" type="standard" depart="3334.60" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2802" type="standard" depart="3334.87" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2803" type="standard" depart="3336.05" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2804" type="standard" depart="3337.68" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2805" type="standard" depart="3338.78" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2806" type="standard" depart="3339.05" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2807" type="standard" depart="3339.31" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2808" type="standard" depart="3339.42" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2809" type="standard" depart="3341.86" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2810" type="standard" depart="3343.05" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2811" type="standard" depart="3343.47" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2812" type="standard" depart="3343.88" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2813" type="standard" depart="3344.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2814" type="standard" depart="3345.93" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2815" type="standard" depart="3351.04" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2816" type="standard" depart="3351.85" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2817" type="standard" depart="3359.62" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2818" type="standard" depart="3369.37" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2819" type="standard" depart="3371.88" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2820" type="standard" depart="3372.07" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2821" type="standard" depart="3375.03" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2822" type="standard" depart="3375.12" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2823" type="standard" depart="3379.25" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2824" type="standard" depart="3379.43" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2825" type="standard" depart="3379.76" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2826" type="standard" depart="3380.09" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2827" type="standard" depart="3381.44" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2828" type="standard" depart="3382.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2829" type="standard" depart="3382.65" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2830" type="standard" depart="3383.08" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2831" type="standard" depart="3387.77" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2832" type="standard" depart="3389.14" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2833" type="standard" depart="3389.18" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2834" type="standard" depart="3391.41" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2835" type="standard" depart="3391.45" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2836" type="standard" depart="3396.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2837" type="standard" depart="3396.91" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2838" type="standard" depart="3397.21" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2839" type="standard" depart="3400.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2840" type="standard" depart="3403.16" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2841" type="standard" depart="3403.34" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2842" type="standard" depart="3404.34" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2843" type="standard" depart="3404.90" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_0"/></vehicle>
  <vehicle id="flow_2844" type="standard" depart="3405.87" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2845" type="standard" depart="3407.85" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2846" type="standard" depart="3420.39" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_0 road_2_3_1 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2847" type="standard" depart="3420.85" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2848" type="standard" depart="3420.85" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_1"/></vehicle>
  <vehicle id="flow_2849" type="standard" depart="3421.64" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2850" type="standard" depart="3422.76" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2851" type="standard" depart="3423.58" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2852" type="standard" depart="3426.12" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2853" type="standard" depart="3427.23" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2854" type="standard" depart="3434.86" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2855" type="standard" depart="3435.07" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_2856" type="standard" depart="3435.64" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_2 road_3_3_1 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2857" type="standard" depart="3439.95" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2858" type="standard" depart="3441.54" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2859" type="standard" depart="3448.16" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2860" type="standard" depart="3450.28" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2861" type="standard" depart="3455.18" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2862" type="standard" depart="3455.34" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2863" type="standard" depart="3455.56" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2864" type="standard" depart="3456.62" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2865" type="standard" depart="3456.72" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2866" type="standard" depart="3456.81" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2867" type="standard" depart="3458.87" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2868" type="standard" depart="3460.09" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2869" type="standard" depart="3460.33" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2870" type="standard" depart="3460.79" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2871" type="standard" depart="3461.28" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2872" type="standard" depart="3461.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2873" type="standard" depart="3463.73" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2874" type="standard" depart="3464.43" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_2 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2875" type="standard" depart="3464.74" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2876" type="standard" depart="3465.37" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2877" type="standard" depart="3469.03" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_3 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2878" type="standard" depart="3469.29" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_0 road_4_1_3"/></vehicle>
  <vehicle id="flow_2879" type="standard" depart="3470.40" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2880" type="standard" depart="3472.29" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2881" type="standard" depart="3472.75" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2882" type="standard" depart="3473.03" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2883" type="standard" depart="3474.87" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2884" type="standard" depart="3474.88" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_1 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2885" type="standard" depart="3475.35" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_0"/></vehicle>
  <vehicle id="flow_2886" type="standard" depart="3479.73" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2887" type="standard" depart="3480.68" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_3 road_1_2_2"/></vehicle>
  <vehicle id="flow_2888" type="standard" depart="3480.91" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2889" type="standard" depart="3483.23" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2890" type="standard" depart="3483.79" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2891" type="standard" depart="3485.88" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2892" type="standard" depart="3486.94" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_1 road_1_3_0 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2893" type="standard" depart="3488.23" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2894" type="standard" depart="3488.74" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2895" type="standard" depart="3489.10" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2896" type="standard" depart="3489.68" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2897" type="standard" depart="3490.26" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2898" type="standard" depart="3494.59" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2899" type="standard" depart="3498.14" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2900" type="standard" depart="3498.48" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2901" type="standard" depart="3499.34" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2902" type="standard" depart="3501.66" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2903" type="standard" depart="3502.56" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_2 road_2_3_2 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2904" type="standard" depart="3504.06" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2905" type="standard" depart="3507.09" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2906" type="standard" depart="3507.09" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2907" type="standard" depart="3509.96" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2908" type="standard" depart="3510.63" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2909" type="standard" depart="3510.64" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2910" type="standard" depart="3511.00" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_3 road_4_1_2 road_3_1_2 road_2_1_2 road_1_1_1 road_1_2_1 road_1_3_2"/></vehicle>
  <vehicle id="flow_2911" type="standard" depart="3512.18" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2912" type="standard" depart="3514.03" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2913" type="standard" depart="3514.21" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_0 road_4_2_3 road_4_1_0"/></vehicle>
  <vehicle id="flow_2914" type="standard" depart="3514.49" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2915" type="standard" depart="3514.72" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2916" type="standard" depart="3517.54" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2917" type="standard" depart="3518.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2918" type="standard" depart="3518.61" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2919" type="standard" depart="3518.65" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2920" type="standard" depart="3518.98" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2921" type="standard" depart="3521.23" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2922" type="standard" depart="3521.25" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2923" type="standard" depart="3523.97" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2924" type="standard" depart="3524.04" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2925" type="standard" depart="3524.25" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_3 road_4_2_0"/></vehicle>
  <vehicle id="flow_2926" type="standard" depart="3524.56" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2927" type="standard" depart="3524.56" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_1 road_4_4_1"/></vehicle>
  <vehicle id="flow_2928" type="standard" depart="3525.03" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2929" type="standard" depart="3525.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_2930" type="standard" depart="3525.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2931" type="standard" depart="3525.17" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2932" type="standard" depart="3525.20" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
  <vehicle id="flow_2933" type="standard" depart="3525.58" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_0 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2934" type="standard" depart="3526.30" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2935" type="standard" depart="3526.99" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2936" type="standard" depart="3530.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2937" type="standard" depart="3531.02" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2938" type="standard" depart="3532.55" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_1 road_4_3_0"/></vehicle>
  <vehicle id="flow_2939" type="standard" depart="3533.32" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2940" type="standard" depart="3538.20" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2941" type="standard" depart="3538.66" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2942" type="standard" depart="3538.81" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_1 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2943" type="standard" depart="3545.99" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2944" type="standard" depart="3548.03" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2945" type="standard" depart="3550.23" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_3"/></vehicle>
  <vehicle id="flow_2946" type="standard" depart="3551.02" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2947" type="standard" depart="3556.25" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_3 road_2_3_2 road_1_3_1 road_1_4_1"/></vehicle>
  <vehicle id="flow_2948" type="standard" depart="3556.26" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_3 road_1_2_3 road_1_1_2"/></vehicle>
  <vehicle id="flow_2949" type="standard" depart="3556.75" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_3 road_1_3_2"/></vehicle>
  <vehicle id="flow_2950" type="standard" depart="3557.05" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2951" type="standard" depart="3559.18" departLane="best" departSpeed="max"><route edges="road_2_5_3 road_2_4_2 road_1_4_1"/></vehicle>
  <vehicle id="flow_2952" type="standard" depart="3559.66" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2953" type="standard" depart="3559.67" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_3 road_4_3_2 road_3_3_1 road_3_4_2 road_2_4_2 road_1_4_2"/></vehicle>
  <vehicle id="flow_2954" type="standard" depart="3563.92" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_1"/></vehicle>
  <vehicle id="flow_2955" type="standard" depart="3567.79" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_2 road_2_1_1 road_2_2_1 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2956" type="standard" depart="3571.32" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2957" type="standard" depart="3571.80" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_1 road_4_4_0"/></vehicle>
  <vehicle id="flow_2958" type="standard" depart="3571.91" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_2 road_2_2_1 road_2_3_0 road_3_3_3 road_3_2_2 road_2_2_2 road_1_2_2"/></vehicle>
  <vehicle id="flow_2959" type="standard" depart="3576.59" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_1 road_1_2_1 road_1_3_1 road_1_4_2"/></vehicle>
  <vehicle id="flow_2960" type="standard" depart="3580.64" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2961" type="standard" depart="3581.74" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2962" type="standard" depart="3583.14" departLane="best" departSpeed="max"><route edges="road_5_2_2 road_4_2_2 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2963" type="standard" depart="3585.75" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_2 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_0 road_3_1_3"/></vehicle>
  <vehicle id="flow_2964" type="standard" depart="3585.97" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_3 road_2_3_3 road_2_2_3 road_2_1_2 road_1_1_2"/></vehicle>
  <vehicle id="flow_2965" type="standard" depart="3586.65" departLane="best" departSpeed="max"><route edges="road_3_5_3 road_3_4_3 road_3_3_3 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2966" type="standard" depart="3586.65" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2967" type="standard" depart="3586.83" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_0 road_3_2_3 road_3_1_3"/></vehicle>
  <vehicle id="flow_2968" type="standard" depart="3587.19" departLane="best" departSpeed="max"><route edges="road_0_2_0 road_1_2_0 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2969" type="standard" depart="3587.70" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_1"/></vehicle>
  <vehicle id="flow_2970" type="standard" depart="3589.24" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2971" type="standard" depart="3592.48" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_3 road_4_2_3 road_4_1_3"/></vehicle>
  <vehicle id="flow_2972" type="standard" depart="3592.52" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_3 road_2_2_2 road_1_2_3 road_1_1_3"/></vehicle>
  <vehicle id="flow_2973" type="standard" depart="3592.86" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_1"/></vehicle>
  <vehicle id="flow_2974" type="standard" depart="3593.98" departLane="best" departSpeed="max"><route edges="road_0_4_0 road_1_4_0 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2975" type="standard" depart="3594.94" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_1 road_2_3_1 road_2_4_0 road_3_4_3 road_3_3_2 road_2_3_1 road_2_4_0 road_3_4_0 road_4_4_0"/></vehicle>
  <vehicle id="flow_2976" type="standard" depart="3597.07" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_3"/></vehicle>
  <vehicle id="flow_2977" type="standard" depart="3597.31" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_0 road_3_1_0 road_4_1_0"/></vehicle>
  <vehicle id="flow_2978" type="standard" depart="3597.88" departLane="best" departSpeed="max"><route edges="road_2_0_1 road_2_1_1 road_2_2_0 road_3_2_1 road_3_3_1 road_3_4_1"/></vehicle>
  <vehicle id="flow_2979" type="standard" depart="3599.42" departLane="best" departSpeed="max"><route edges="road_0_1_0 road_1_1_0 road_2_1_1 road_2_2_0 road_3_2_0 road_4_2_1 road_4_3_2 road_3_3_2 road_2_3_2 road_1_3_2"/></vehicle>
  <vehicle id="flow_2980" type="standard" depart="3599.55" departLane="best" departSpeed="max"><route edges="road_5_3_2 road_4_3_2 road_3_3_2 road_2_3_1 road_2_4_1"/></vehicle>
  <vehicle id="flow_2981" type="standard" depart="3599.98" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_3 road_2_2_3 road_2_1_3"/></vehicle>
  <vehicle id="flow_2982" type="standard" depart="3600.00" departLane="best" departSpeed="max"><route edges="road_0_3_0 road_1_3_0 road_2_3_0 road_3_3_0 road_4_3_0"/></vehicle>
</routes>
