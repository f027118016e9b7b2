<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-23T14:22:23.057374+00:00 by Eclipse SUMO netconvert 1.29.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmp__f055nd/n.nod.xml"/>
        <edge-files value="/tmp/tmp__f055nd/e.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/real_shaped/star/star.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <junctions.join value="false"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-380.40,-123.60,380.40,650.00" origBoundary="-380.40,-123.60,380.40,650.00" projParameter="!"/>

    <edge id=":R1_0" function="internal">
        <lane id=":R1_0_0" index="0" speed="3.65" length="4.67" shape="379.91,-125.12 381.29,-124.73 381.92,-124.09 381.79,-123.21 380.89,-122.08"/>
    </edge>
    <edge id=":R2_0" function="internal">
        <lane id=":R2_0_0" index="0" speed="3.65" length="4.67" shape="236.39,322.66 236.45,324.10 236.04,324.89 235.16,325.04 233.81,324.54"/>
    </edge>
    <edge id=":R3_0" function="internal">
        <lane id=":R3_0_0" index="0" speed="3.65" length="4.67" shape="-233.81,324.54 -235.16,325.04 -236.04,324.89 -236.45,324.10 -236.39,322.66"/>
    </edge>
    <edge id=":R4_0" function="internal">
        <lane id=":R4_0_0" index="0" speed="3.65" length="4.67" shape="-380.89,-122.08 -381.79,-123.21 -381.92,-124.09 -381.29,-124.73 -379.91,-125.12"/>
    </edge>
    <edge id=":T_0" function="internal">
        <lane id=":T_0_0" index="0" speed="7.33" length="11.73" shape="-1.60,357.20 -2.15,354.75 -3.80,353.00 -6.55,351.95 -10.40,351.60"/>
    </edge>
    <edge id=":T_1" function="internal">
        <lane id=":T_1_0" index="0" speed="13.89" length="14.62" shape="-1.60,357.20 -2.10,353.88 -3.20,350.89 -4.30,347.46 -4.80,342.80"/>
        <lane id=":T_1_1" index="1" speed="13.89" length="14.62" shape="-1.60,357.20 -1.60,342.80"/>
    </edge>
    <edge id=":T_3" function="internal">
        <lane id=":T_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,357.20 -0.80,356.00"/>
    </edge>
    <edge id=":T_10" function="internal">
        <lane id=":T_10_0" index="0" speed="3.65" length="3.23" shape="-0.80,356.00 0.00,355.60 0.80,356.00 1.60,357.20"/>
    </edge>
    <edge id=":T_4" function="internal">
        <lane id=":T_4_0" index="0" speed="13.89" length="14.83" shape="4.80,342.80 4.30,347.46 3.20,350.89 2.10,353.88 1.60,357.20"/>
    </edge>
    <edge id=":T_5" function="internal">
        <lane id=":T_5_0" index="0" speed="8.67" length="3.71" shape="1.60,342.80 0.89,346.44"/>
    </edge>
    <edge id=":T_6" function="internal">
        <lane id=":T_6_0" index="0" speed="3.65" length="1.44" shape="1.60,342.80 0.80,344.00"/>
    </edge>
    <edge id=":T_11" function="internal">
        <lane id=":T_11_0" index="0" speed="8.67" length="13.14" shape="0.89,346.44 0.85,346.65 -1.40,349.40 -5.15,351.05 -10.40,351.60"/>
    </edge>
    <edge id=":T_12" function="internal">
        <lane id=":T_12_0" index="0" speed="3.65" length="3.23" shape="0.80,344.00 0.00,344.40 -0.80,344.00 -1.60,342.80"/>
    </edge>
    <edge id=":T_7" function="internal">
        <lane id=":T_7_0" index="0" speed="6.51" length="9.03" shape="-10.40,348.40 -7.95,348.05 -6.20,347.00 -5.15,345.25 -4.80,342.80"/>
    </edge>
    <edge id=":T_8" function="internal">
        <lane id=":T_8_0" index="0" speed="8.67" length="16.85" shape="-10.40,348.40 -5.15,348.95 -1.40,350.60 0.85,353.35 1.60,357.20"/>
    </edge>
    <edge id=":T_9" function="internal">
        <lane id=":T_9_0" index="0" speed="3.65" length="1.44" shape="-10.40,348.40 -9.20,349.20"/>
    </edge>
    <edge id=":T_13" function="internal">
        <lane id=":T_13_0" index="0" speed="3.65" length="3.23" shape="-9.20,349.20 -8.80,350.00 -9.20,350.80 -10.40,351.60"/>
    </edge>
    <edge id=":TN_0" function="internal">
        <lane id=":TN_0_0" index="0" speed="3.65" length="4.67" shape="1.60,650.00 0.80,651.20 0.00,651.60 -0.80,651.20 -1.60,650.00"/>
    </edge>
    <edge id=":TW_0" function="internal">
        <lane id=":TW_0_0" index="0" speed="3.65" length="4.67" shape="-300.00,351.60 -301.20,350.80 -301.60,350.00 -301.20,349.20 -300.00,348.40"/>
    </edge>
    <edge id=":X_0" function="internal">
        <lane id=":X_0_0" index="0" speed="5.46" length="10.42" shape="-4.80,23.70 -5.13,20.24 -6.11,18.81 -7.75,19.39 -10.05,21.99"/>
    </edge>
    <edge id=":X_1" function="internal">
        <lane id=":X_1_0" index="0" speed="12.57" length="27.79" shape="-4.80,23.70 -5.23,13.24 -6.52,5.46 -8.67,0.34 -11.69,-2.12"/>
    </edge>
    <edge id=":X_2" function="internal">
        <lane id=":X_2_0" index="0" speed="13.37" length="31.52" shape="-1.60,23.70 -0.97,12.62 0.92,4.23 4.07,-1.45 8.49,-4.44"/>
    </edge>
    <edge id=":X_3" function="internal">
        <lane id=":X_3_0" index="0" speed="7.72" length="22.62" shape="-1.60,23.70 -0.15,17.27 3.45,12.83 8.09,11.57 12.63,14.67"/>
    </edge>
    <edge id=":X_4" function="internal">
        <lane id=":X_4_0" index="0" speed="3.65" length="2.34" shape="-1.60,23.70 -0.80,22.50 0.00,22.10"/>
    </edge>
    <edge id=":X_27" function="internal">
        <lane id=":X_27_0" index="0" speed="3.65" length="2.34" shape="0.00,22.10 0.80,22.50 1.60,23.70"/>
    </edge>
    <edge id=":X_5" function="internal">
        <lane id=":X_5_0" index="0" speed="6.22" length="14.05" shape="10.05,16.55 7.75,14.29 6.11,14.73 5.13,17.86 4.80,23.70"/>
    </edge>
    <edge id=":X_6" function="internal">
        <lane id=":X_6_0" index="0" speed="9.50" length="25.36" shape="10.05,16.55 5.76,12.73 0.99,12.36 -4.28,15.45 -10.05,21.99"/>
    </edge>
    <edge id=":X_7" function="internal">
        <lane id=":X_7_0" index="0" speed="13.89" length="28.79" shape="10.05,16.55 6.08,12.14 -0.14,6.28 -6.70,0.88 -11.69,-2.12"/>
    </edge>
    <edge id=":X_8" function="internal">
        <lane id=":X_8_0" index="0" speed="9.48" length="4.13" shape="10.05,16.55 7.80,13.08"/>
    </edge>
    <edge id=":X_9" function="internal">
        <lane id=":X_9_0" index="0" speed="3.65" length="1.32" shape="10.05,16.55 9.99,15.23"/>
    </edge>
    <edge id=":X_28" function="internal">
        <lane id=":X_28_0" index="0" speed="9.48" length="21.07" shape="7.80,13.08 5.60,9.70 3.23,3.63 3.87,-1.23 8.49,-4.44"/>
    </edge>
    <edge id=":X_29" function="internal">
        <lane id=":X_29_0" index="0" speed="3.65" length="3.35" shape="9.99,15.23 9.99,15.11 10.40,14.31 11.28,14.17 12.63,14.67"/>
    </edge>
    <edge id=":X_10" function="internal">
        <lane id=":X_10_0" index="0" speed="7.49" length="15.26" shape="10.47,1.65 8.39,3.18 8.06,5.86 9.47,9.69 12.63,14.67"/>
    </edge>
    <edge id=":X_11" function="internal">
        <lane id=":X_11_0" index="0" speed="11.62" length="23.65" shape="10.47,1.65 7.99,3.72 6.22,8.08 5.15,14.74 4.80,23.70"/>
    </edge>
    <edge id=":X_12" function="internal">
        <lane id=":X_12_0" index="0" speed="13.89" length="30.36" shape="10.47,1.65 4.07,4.99 -1.15,9.95 -5.70,15.84 -10.05,21.99"/>
        <lane id=":X_12_1" index="1" speed="13.89" length="30.36" shape="9.48,-1.40 2.84,2.13 -2.94,7.48 -8.04,13.77 -12.63,20.11"/>
    </edge>
    <edge id=":X_14" function="internal">
        <lane id=":X_14_0" index="0" speed="13.89" length="2.44" shape="9.48,-1.40 7.09,-0.89"/>
    </edge>
    <edge id=":X_15" function="internal">
        <lane id=":X_15_0" index="0" speed="3.65" length="1.27" shape="9.48,-1.40 8.25,-1.74"/>
    </edge>
    <edge id=":X_30" function="internal">
        <lane id=":X_30_0" index="0" speed="13.89" length="19.14" shape="7.09,-0.89 2.83,0.01 -2.89,-0.02 -7.71,-0.92 -11.69,-2.12"/>
    </edge>
    <edge id=":X_31" function="internal">
        <lane id=":X_31_0" index="0" speed="3.65" length="3.40" shape="8.25,-1.74 8.09,-1.79 7.46,-2.42 7.59,-3.31 8.49,-4.44"/>
    </edge>
    <edge id=":X_16" function="internal">
        <lane id=":X_16_0" index="0" speed="13.89" length="18.64" shape="-10.70,-5.16 -7.08,-4.47 -3.09,-4.68 1.64,-5.71 7.50,-7.48"/>
    </edge>
    <edge id=":X_17" function="internal">
        <lane id=":X_17_0" index="0" speed="13.89" length="30.75" shape="-10.70,-5.16 -5.46,-1.98 1.65,3.82 8.42,10.08 12.63,14.67"/>
    </edge>
    <edge id=":X_18" function="internal">
        <lane id=":X_18_0" index="0" speed="13.74" length="7.69" shape="-10.70,-5.16 -5.32,-1.86 -4.57,-0.71"/>
    </edge>
    <edge id=":X_19" function="internal">
        <lane id=":X_19_0" index="0" speed="10.35" length="6.59" shape="-10.70,-5.16 -5.30,-1.39"/>
    </edge>
    <edge id=":X_20" function="internal">
        <lane id=":X_20_0" index="0" speed="3.65" length="1.44" shape="-10.70,-5.16 -9.80,-4.03"/>
    </edge>
    <edge id=":X_32" function="internal">
        <lane id=":X_32_0" index="0" speed="13.74" length="25.65" shape="-4.57,-0.71 -1.47,4.05 0.83,12.57 1.60,23.70"/>
    </edge>
    <edge id=":X_33" function="internal">
        <lane id=":X_33_0" index="0" speed="10.35" length="23.74" shape="-5.30,-1.39 -5.17,-1.29 -4.41,4.55 -7.28,11.86 -12.63,20.11"/>
    </edge>
    <edge id=":X_34" function="internal">
        <lane id=":X_34_0" index="0" speed="3.65" length="3.23" shape="-9.80,-4.03 -9.67,-3.14 -10.30,-2.51 -11.69,-2.12"/>
    </edge>
    <edge id=":X_21" function="internal">
        <lane id=":X_21_0" index="0" speed="8.75" length="21.31" shape="-17.81,16.35 -12.92,8.99 -10.27,3.46 -9.86,-0.24 -11.69,-2.12"/>
    </edge>
    <edge id=":X_22" function="internal">
        <lane id=":X_22_0" index="0" speed="13.89" length="34.23" shape="-17.81,16.35 -12.72,9.65 -6.52,2.56 0.36,-3.59 7.50,-7.48"/>
        <lane id=":X_22_1" index="1" speed="13.89" length="34.23" shape="-15.22,18.23 -10.38,11.71 -4.73,5.02 1.60,-0.73 8.49,-4.44"/>
    </edge>
    <edge id=":X_24" function="internal">
        <lane id=":X_24_0" index="0" speed="11.06" length="6.52" shape="-15.22,18.23 -10.85,13.40"/>
    </edge>
    <edge id=":X_25" function="internal">
        <lane id=":X_25_0" index="0" speed="7.91" length="2.58" shape="-15.22,18.23 -13.17,16.66"/>
    </edge>
    <edge id=":X_26" function="internal">
        <lane id=":X_26_0" index="0" speed="3.65" length="1.44" shape="-15.22,18.23 -13.87,17.73"/>
    </edge>
    <edge id=":X_35" function="internal">
        <lane id=":X_35_0" index="0" speed="11.06" length="28.29" shape="-10.85,13.40 -8.29,10.57 -1.29,6.98 5.70,8.12 12.63,14.67"/>
    </edge>
    <edge id=":X_36" function="internal">
        <lane id=":X_36_0" index="0" speed="7.91" length="21.21" shape="-13.17,16.66 -10.16,14.35 -4.65,14.30 -0.22,17.58 1.60,23.70"/>
    </edge>
    <edge id=":X_37" function="internal">
        <lane id=":X_37_0" index="0" speed="3.65" length="3.23" shape="-13.87,17.73 -12.99,17.88 -12.58,18.67 -12.63,20.11"/>
    </edge>

    <edge id="R1_X" from="R1" to="X" priority="-1">
        <lane id="R1_X_0" index="0" speed="13.89" length="390.53" shape="381.88,-119.03 10.47,1.65"/>
        <lane id="R1_X_1" index="1" speed="13.89" length="390.53" shape="380.89,-122.08 9.48,-1.40"/>
    </edge>
    <edge id="R2_X" from="R2" to="X" priority="-1">
        <lane id="R2_X_0" index="0" speed="13.89" length="380.69" shape="233.81,324.54 10.05,16.55"/>
    </edge>
    <edge id="R3_X" from="R3" to="X" priority="-1">
        <lane id="R3_X_0" index="0" speed="13.89" length="376.29" shape="-238.98,320.78 -17.81,16.35"/>
        <lane id="R3_X_1" index="1" speed="13.89" length="376.29" shape="-236.39,322.66 -15.22,18.23"/>
    </edge>
    <edge id="R4_X" from="R4" to="X" priority="-1">
        <lane id="R4_X_0" index="0" speed="13.89" length="388.21" shape="-379.91,-125.12 -10.70,-5.16"/>
    </edge>
    <edge id="TN_T" from="TN" to="T" priority="-1">
        <lane id="TN_T_0" index="0" speed="13.89" length="292.80" shape="-1.60,650.00 -1.60,357.20"/>
    </edge>
    <edge id="TW_T" from="TW" to="T" priority="-1">
        <lane id="TW_T_0" index="0" speed="13.89" length="289.60" shape="-300.00,348.40 -10.40,348.40"/>
    </edge>
    <edge id="T_TN" from="T" to="TN" priority="-1">
        <lane id="T_TN_0" index="0" speed="13.89" length="292.80" shape="1.60,357.20 1.60,650.00"/>
    </edge>
    <edge id="T_TW" from="T" to="TW" priority="-1">
        <lane id="T_TW_0" index="0" speed="13.89" length="289.60" shape="-10.40,351.60 -300.00,351.60"/>
    </edge>
    <edge id="T_X" from="T" to="X" priority="-1">
        <lane id="T_X_0" index="0" speed="13.89" length="319.10" shape="-4.80,342.80 -4.80,23.70"/>
        <lane id="T_X_1" index="1" speed="13.89" length="319.10" shape="-1.60,342.80 -1.60,23.70"/>
    </edge>
    <edge id="X_R1" from="X" to="R1" priority="-1">
        <lane id="X_R1_0" index="0" speed="13.89" length="390.53" shape="7.50,-7.48 378.92,-128.17"/>
        <lane id="X_R1_1" index="1" speed="13.89" length="390.53" shape="8.49,-4.44 379.91,-125.12"/>
    </edge>
    <edge id="X_R2" from="X" to="R2" priority="-1">
        <lane id="X_R2_0" index="0" speed="13.89" length="380.69" shape="12.63,14.67 236.39,322.66"/>
    </edge>
    <edge id="X_R3" from="X" to="R3" priority="-1">
        <lane id="X_R3_0" index="0" speed="13.89" length="376.29" shape="-10.05,21.99 -231.22,326.42"/>
        <lane id="X_R3_1" index="1" speed="13.89" length="376.29" shape="-12.63,20.11 -233.81,324.54"/>
    </edge>
    <edge id="X_R4" from="X" to="R4" priority="-1">
        <lane id="X_R4_0" index="0" speed="13.89" length="388.21" shape="-11.69,-2.12 -380.89,-122.08"/>
    </edge>
    <edge id="X_T" from="X" to="T" priority="-1">
        <lane id="X_T_0" index="0" speed="13.89" length="319.10" shape="4.80,23.70 4.80,342.80"/>
        <lane id="X_T_1" index="1" speed="13.89" length="319.10" shape="1.60,23.70 1.60,342.80"/>
    </edge>

    <tlLogic id="T" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGgGggrrr"/>
        <phase duration="3"  state="yyyyGggrrr"/>
        <phase duration="6"  state="rrrrGGGrrr"/>
        <phase duration="3"  state="rrrryyyrrr"/>
        <phase duration="37" state="GrrrrrrGGg"/>
        <phase duration="3"  state="Grrrrrryyy"/>
    </tlLogic>
    <tlLogic id="X" type="static" programID="0" offset="0">
        <phase duration="23" state="rrrrrrrrrrGGGGggrrrrrGGGggg"/>
        <phase duration="3"  state="rrrrrrrrrryyyyyyrrrrryyyyyy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="24" state="rrrrrGGGggrrrrrrGGgggrrrrrr"/>
        <phase duration="3"  state="rrrrryyyggrrrrrryygggrrrrrr"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGGGrrrrrr"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryyyrrrrrr"/>
        <phase duration="24" state="GGGGgGrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="R1" type="priority" x="380.40" y="-123.60" incLanes="X_R1_0 X_R1_1" intLanes=":R1_0_0" shape="380.40,-123.60 378.42,-129.69 380.40,-123.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="R2" type="priority" x="235.10" y="323.60" incLanes="X_R2_0" intLanes=":R2_0_0" shape="235.10,323.60 237.69,321.72 235.10,323.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="R3" type="priority" x="-235.10" y="323.60" incLanes="X_R3_0 X_R3_1" intLanes=":R3_0_0" shape="-235.10,323.60 -229.92,327.36 -235.10,323.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="R4" type="priority" x="-380.40" y="-123.60" incLanes="X_R4_0" intLanes=":R4_0_0" shape="-380.40,-123.60 -381.39,-120.56 -380.40,-123.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="T" type="traffic_light" x="0.00" y="350.00" incLanes="TN_T_0 X_T_0 X_T_1 TW_T_0" intLanes=":T_0_0 :T_1_0 :T_1_1 :T_10_0 :T_4_0 :T_11_0 :T_12_0 :T_7_0 :T_8_0 :T_13_0" shape="-3.20,357.20 3.20,357.20 3.44,354.08 4.03,351.83 5.57,348.17 6.16,345.92 6.40,342.80 -6.40,342.80 -6.84,345.02 -7.40,345.80 -8.18,346.36 -9.18,346.69 -10.40,346.80 -10.40,353.20 -8.20,353.31 -6.40,353.64 -5.00,354.20 -4.00,354.98 -3.40,355.98">
        <request index="0" response="0000000000" foes="1000100000" cont="0"/>
        <request index="1" response="0000000000" foes="0111100000" cont="0"/>
        <request index="2" response="0000000000" foes="0111100000" cont="0"/>
        <request index="3" response="0100010000" foes="0100010000" cont="1"/>
        <request index="4" response="0000000000" foes="0100001000" cont="0"/>
        <request index="5" response="0000000111" foes="1100000111" cont="1"/>
        <request index="6" response="0000000110" foes="0000000110" cont="1"/>
        <request index="7" response="0000000110" foes="0000000110" cont="0"/>
        <request index="8" response="0000110110" foes="0000111110" cont="0"/>
        <request index="9" response="0000100001" foes="0000100001" cont="1"/>
    </junction>
    <junction id="TN" type="priority" x="0.00" y="650.00" incLanes="T_TN_0" intLanes=":TN_0_0" shape="0.00,650.00 3.20,650.00 0.00,650.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="TW" type="priority" x="-300.00" y="350.00" incLanes="T_TW_0" intLanes=":TW_0_0" shape="-300.00,350.00 -300.00,353.20 -300.00,350.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="X" type="traffic_light" x="0.00" y="0.00" incLanes="T_X_0 T_X_1 R2_X_0 R1_X_0 R1_X_1 R4_X_0 R3_X_0 R3_X_1" intLanes=":X_0_0 :X_1_0 :X_2_0 :X_3_0 :X_27_0 :X_5_0 :X_6_0 :X_7_0 :X_28_0 :X_29_0 :X_10_0 :X_11_0 :X_12_0 :X_12_1 :X_30_0 :X_31_0 :X_16_0 :X_17_0 :X_32_0 :X_33_0 :X_34_0 :X_21_0 :X_22_0 :X_22_1 :X_35_0 :X_36_0 :X_37_0" shape="-6.40,23.70 6.40,23.70 6.47,20.90 6.66,18.81 6.99,17.42 7.44,16.74 8.03,16.76 8.75,17.49 13.93,13.73 11.96,10.84 10.59,8.41 9.80,6.43 9.60,4.89 9.99,3.81 10.96,3.17 7.00,-9.01 3.44,-7.72 0.71,-6.61 -1.60,-5.83 -3.91,-5.49 -6.64,-5.73 -10.20,-6.68 -12.18,-0.59 -11.26,1.73 -12.01,4.03 -13.57,7.07 -15.93,10.86 -19.11,15.41 -8.75,22.93 -7.44,21.58 -6.99,21.51 -6.66,21.84 -6.47,22.57">
        <request index="0"  response="000000000000011000000000000" foes="000000000000011000001000000" cont="0"/>
        <request index="1"  response="011111010000111000010000000" foes="011111110000111000011000000" cont="0"/>
        <request index="2"  response="011110001100111000110000000" foes="011110001101111000111000000" cont="0"/>
        <request index="3"  response="011000001100000110110000000" foes="011000001100000111111000000" cont="0"/>
        <request index="4"  response="010000001000000000000000000" foes="010000001000000000000000000" cont="1"/>
        <request index="5"  response="000000000000000100000000000" foes="000000000000000100000000000" cont="0"/>
        <request index="6"  response="010000000000011100000001111" foes="010000001000011100000001111" cont="0"/>
        <request index="7"  response="001111000000111100000000000" foes="001111111000111100000001110" cont="0"/>
        <request index="8"  response="001110000100111100000001100" foes="001110000101111100000001100" cont="1"/>
        <request index="9"  response="001000000100000010000001000" foes="001000000100000010000001000" cont="1"/>
        <request index="10" response="000000000000000000000000000" foes="001000000100000001000001000" cont="0"/>
        <request index="11" response="000000000000000000100000000" foes="001000000100000000111101000" cont="0"/>
        <request index="12" response="000000001000000000100000000" foes="111000011100000000111000111" cont="0"/>
        <request index="13" response="000000011000000000100000000" foes="111000011100000000111000111" cont="0"/>
        <request index="14" response="000111011000000000100000000" foes="000111111100000000110000110" cont="1"/>
        <request index="15" response="000110000000000000100000100" foes="000110000000000000100000100" cont="1"/>
        <request index="16" response="000110000000000000000000000" foes="000110000000000000000000000" cont="0"/>
        <request index="17" response="001110000000111110000000000" foes="001110000000111111100001100" cont="0"/>
        <request index="18" response="011110000000111000011000000" foes="011110000000111000011011100" cont="1"/>
        <request index="19" response="011110000000111000010000010" foes="111110000000111000010000010" cont="1"/>
        <request index="20" response="000001000000100000010000010" foes="000001000000100000010000010" cont="1"/>
        <request index="21" response="000000000000000000000000000" foes="000000100000100000010000010" cont="0"/>
        <request index="22" response="000000011000000000000000000" foes="000000011111100000110000110" cont="0"/>
        <request index="23" response="000000011000000000100000000" foes="000000011111100000110000110" cont="0"/>
        <request index="24" response="000000011000011110100000000" foes="000000011100011111110001110" cont="1"/>
        <request index="25" response="000000011000011000000000000" foes="000000011000011000001011110" cont="1"/>
        <request index="26" response="000000010000011000000000000" foes="000000010000011000000000000" cont="1"/>
    </junction>

    <junction id=":T_10_0" type="internal" x="-0.80" y="356.00" incLanes=":T_3_0 TW_T_0 X_T_0" intLanes=":T_4_0 :T_8_0"/>
    <junction id=":T_11_0" type="internal" x="0.89" y="346.44" incLanes=":T_5_0 TN_T_0" intLanes=":T_0_0 :T_1_0 :T_1_1 :T_8_0 :T_9_0"/>
    <junction id=":T_12_0" type="internal" x="0.80" y="344.00" incLanes=":T_6_0 TN_T_0 TW_T_0" intLanes=":T_1_0 :T_1_1 :T_7_0"/>
    <junction id=":T_13_0" type="internal" x="-9.20" y="349.20" incLanes=":T_9_0 TN_T_0 X_T_1" intLanes=":T_0_0 :T_5_0"/>
    <junction id=":X_27_0" type="internal" x="0.00" y="22.10" incLanes=":X_4_0 R1_X_0 R2_X_0 R3_X_1 R4_X_0" intLanes=":X_5_0 :X_11_0 :X_18_0 :X_25_0"/>
    <junction id=":X_28_0" type="internal" x="7.80" y="13.08" incLanes=":X_8_0 R4_X_0" intLanes=":X_2_0 :X_3_0 :X_11_0 :X_12_0 :X_12_1 :X_14_0 :X_15_0 :X_16_0 :X_17_0 :X_22_0 :X_22_1 :X_24_0"/>
    <junction id=":X_29_0" type="internal" x="9.99" y="15.23" incLanes=":X_9_0 R1_X_0 R3_X_1 R4_X_0 T_X_1" intLanes=":X_3_0 :X_10_0 :X_17_0 :X_24_0"/>
    <junction id=":X_30_0" type="internal" x="7.09" y="-0.89" incLanes=":X_14_0 R3_X_0 R3_X_1" intLanes=":X_1_0 :X_2_0 :X_7_0 :X_8_0 :X_17_0 :X_18_0 :X_19_0 :X_20_0 :X_21_0 :X_22_0 :X_22_1"/>
    <junction id=":X_31_0" type="internal" x="8.25" y="-1.74" incLanes=":X_15_0 R2_X_0 R3_X_0 R3_X_1 R4_X_0 T_X_1" intLanes=":X_2_0 :X_8_0 :X_16_0 :X_22_0 :X_22_1"/>
    <junction id=":X_32_0" type="internal" x="-4.57" y="-0.71" incLanes=":X_18_0 R2_X_0" intLanes=":X_2_0 :X_3_0 :X_4_0 :X_5_0 :X_6_0 :X_7_0 :X_11_0 :X_12_0 :X_12_1 :X_14_0 :X_22_0 :X_22_1 :X_24_0 :X_25_0"/>
    <junction id=":X_33_0" type="internal" x="-5.30" y="-1.39" incLanes=":X_19_0 R2_X_0" intLanes=":X_0_0 :X_1_0 :X_6_0 :X_7_0 :X_12_0 :X_12_1 :X_14_0 :X_22_0 :X_22_1 :X_24_0 :X_25_0 :X_26_0"/>
    <junction id=":X_34_0" type="internal" x="-9.80" y="-4.03" incLanes=":X_20_0 R1_X_1 R2_X_0 R3_X_0 T_X_0" intLanes=":X_1_0 :X_7_0 :X_14_0 :X_21_0"/>
    <junction id=":X_35_0" type="internal" x="-10.85" y="13.40" incLanes=":X_24_0 R1_X_0 R1_X_1" intLanes=":X_1_0 :X_2_0 :X_3_0 :X_7_0 :X_8_0 :X_9_0 :X_10_0 :X_11_0 :X_12_0 :X_12_1 :X_17_0 :X_18_0 :X_19_0"/>
    <junction id=":X_36_0" type="internal" x="-13.17" y="16.66" incLanes=":X_25_0 R1_X_0 R1_X_1" intLanes=":X_1_0 :X_2_0 :X_3_0 :X_4_0 :X_5_0 :X_6_0 :X_11_0 :X_12_0 :X_12_1 :X_18_0 :X_19_0"/>
    <junction id=":X_37_0" type="internal" x="-13.87" y="17.73" incLanes=":X_26_0 R1_X_0 R1_X_1 R2_X_0 R4_X_0 T_X_0" intLanes=":X_0_0 :X_6_0 :X_12_0 :X_12_1 :X_19_0"/>

    <connection from="R1_X" to="X_R2" fromLane="0" toLane="0" via=":X_10_0" tl="X" linkIndex="10" dir="r" state="O"/>
    <connection from="R1_X" to="X_T" fromLane="0" toLane="0" via=":X_11_0" tl="X" linkIndex="11" dir="R" state="O"/>
    <connection from="R1_X" to="X_R3" fromLane="0" toLane="0" via=":X_12_0" tl="X" linkIndex="12" dir="s" state="O"/>
    <connection from="R1_X" to="X_R3" fromLane="1" toLane="1" via=":X_12_1" tl="X" linkIndex="13" dir="s" state="O"/>
    <connection from="R1_X" to="X_R4" fromLane="1" toLane="0" via=":X_14_0" tl="X" linkIndex="14" dir="L" state="o"/>
    <connection from="R1_X" to="X_R1" fromLane="1" toLane="1" via=":X_15_0" tl="X" linkIndex="15" dir="t" state="o"/>
    <connection from="R2_X" to="X_T" fromLane="0" toLane="0" via=":X_5_0" tl="X" linkIndex="5" dir="r" state="o"/>
    <connection from="R2_X" to="X_R3" fromLane="0" toLane="0" via=":X_6_0" tl="X" linkIndex="6" dir="r" state="o"/>
    <connection from="R2_X" to="X_R4" fromLane="0" toLane="0" via=":X_7_0" tl="X" linkIndex="7" dir="s" state="o"/>
    <connection from="R2_X" to="X_R1" fromLane="0" toLane="1" via=":X_8_0" tl="X" linkIndex="8" dir="l" state="o"/>
    <connection from="R2_X" to="X_R2" fromLane="0" toLane="0" via=":X_9_0" tl="X" linkIndex="9" dir="t" state="o"/>
    <connection from="R3_X" to="X_R4" fromLane="0" toLane="0" via=":X_21_0" tl="X" linkIndex="21" dir="r" state="O"/>
    <connection from="R3_X" to="X_R1" fromLane="0" toLane="0" via=":X_22_0" tl="X" linkIndex="22" dir="s" state="O"/>
    <connection from="R3_X" to="X_R1" fromLane="1" toLane="1" via=":X_22_1" tl="X" linkIndex="23" dir="s" state="O"/>
    <connection from="R3_X" to="X_R2" fromLane="1" toLane="0" via=":X_24_0" tl="X" linkIndex="24" dir="l" state="o"/>
    <connection from="R3_X" to="X_T" fromLane="1" toLane="1" via=":X_25_0" tl="X" linkIndex="25" dir="l" state="o"/>
    <connection from="R3_X" to="X_R3" fromLane="1" toLane="1" via=":X_26_0" tl="X" linkIndex="26" dir="t" state="o"/>
    <connection from="R4_X" to="X_R1" fromLane="0" toLane="0" via=":X_16_0" tl="X" linkIndex="16" dir="s" state="o"/>
    <connection from="R4_X" to="X_R2" fromLane="0" toLane="0" via=":X_17_0" tl="X" linkIndex="17" dir="L" state="o"/>
    <connection from="R4_X" to="X_T" fromLane="0" toLane="1" via=":X_18_0" tl="X" linkIndex="18" dir="L" state="o"/>
    <connection from="R4_X" to="X_R3" fromLane="0" toLane="1" via=":X_19_0" tl="X" linkIndex="19" dir="l" state="o"/>
    <connection from="R4_X" to="X_R4" fromLane="0" toLane="0" via=":X_20_0" tl="X" linkIndex="20" dir="t" state="o"/>
    <connection from="TN_T" to="T_TW" fromLane="0" toLane="0" via=":T_0_0" tl="T" linkIndex="0" dir="r" state="O"/>
    <connection from="TN_T" to="T_X" fromLane="0" toLane="0" via=":T_1_0" tl="T" linkIndex="1" dir="s" state="O"/>
    <connection from="TN_T" to="T_X" fromLane="0" toLane="1" via=":T_1_1" tl="T" linkIndex="2" dir="s" state="O"/>
    <connection from="TN_T" to="T_TN" fromLane="0" toLane="0" via=":T_3_0" tl="T" linkIndex="3" dir="t" state="o"/>
    <connection from="TW_T" to="T_X" fromLane="0" toLane="0" via=":T_7_0" tl="T" linkIndex="7" dir="r" state="o"/>
    <connection from="TW_T" to="T_TN" fromLane="0" toLane="0" via=":T_8_0" tl="T" linkIndex="8" dir="l" state="o"/>
    <connection from="TW_T" to="T_TW" fromLane="0" toLane="0" via=":T_9_0" tl="T" linkIndex="9" dir="t" state="o"/>
    <connection from="T_TN" to="TN_T" fromLane="0" toLane="0" via=":TN_0_0" dir="t" state="M"/>
    <connection from="T_TW" to="TW_T" fromLane="0" toLane="0" via=":TW_0_0" dir="t" state="M"/>
    <connection from="T_X" to="X_R3" fromLane="0" toLane="0" via=":X_0_0" tl="X" linkIndex="0" dir="r" state="o"/>
    <connection from="T_X" to="X_R4" fromLane="0" toLane="0" via=":X_1_0" tl="X" linkIndex="1" dir="R" state="o"/>
    <connection from="T_X" to="X_R1" fromLane="1" toLane="1" via=":X_2_0" tl="X" linkIndex="2" dir="L" state="o"/>
    <connection from="T_X" to="X_R2" fromLane="1" toLane="0" via=":X_3_0" tl="X" linkIndex="3" dir="l" state="o"/>
    <connection from="T_X" to="X_T" fromLane="1" toLane="1" via=":X_4_0" tl="X" linkIndex="4" dir="t" state="o"/>
    <connection from="X_R1" to="R1_X" fromLane="1" toLane="1" via=":R1_0_0" dir="t" state="M"/>
    <connection from="X_R2" to="R2_X" fromLane="0" toLane="0" via=":R2_0_0" dir="t" state="M"/>
    <connection from="X_R3" to="R3_X" fromLane="1" toLane="1" via=":R3_0_0" dir="t" state="M"/>
    <connection from="X_R4" to="R4_X" fromLane="0" toLane="0" via=":R4_0_0" dir="t" state="M"/>
    <connection from="X_T" to="T_TN" fromLane="0" toLane="0" via=":T_4_0" tl="T" linkIndex="4" dir="s" state="O"/>
    <connection from="X_T" to="T_TW" fromLane="1" toLane="0" via=":T_5_0" tl="T" linkIndex="5" dir="l" state="o"/>
    <connection from="X_T" to="T_X" fromLane="1" toLane="1" via=":T_6_0" tl="T" linkIndex="6" dir="t" state="o"/>

    <connection from=":R1_0" to="R1_X" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":R2_0" to="R2_X" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":R3_0" to="R3_X" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":R4_0" to="R4_X" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":T_0" to="T_TW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T_1" to="T_X" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T_1" to="T_X" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":T_3" to="T_TN" fromLane="0" toLane="0" via=":T_10_0" dir="t" state="m"/>
    <connection from=":T_10" to="T_TN" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":T_4" to="T_TN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T_5" to="T_TW" fromLane="0" toLane="0" via=":T_11_0" dir="l" state="m"/>
    <connection from=":T_11" to="T_TW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":T_6" to="T_X" fromLane="0" toLane="1" via=":T_12_0" dir="t" state="m"/>
    <connection from=":T_12" to="T_X" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":T_7" to="T_X" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T_8" to="T_TN" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":T_9" to="T_TW" fromLane="0" toLane="0" via=":T_13_0" dir="t" state="m"/>
    <connection from=":T_13" to="T_TW" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":TN_0" to="TN_T" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":TW_0" to="TW_T" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":X_0" to="X_R3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":X_1" to="X_R4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":X_2" to="X_R1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":X_3" to="X_R2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":X_4" to="X_T" fromLane="0" toLane="1" via=":X_27_0" dir="t" state="m"/>
    <connection from=":X_27" to="X_T" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":X_5" to="X_T" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":X_6" to="X_R3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":X_7" to="X_R4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_8" to="X_R1" fromLane="0" toLane="1" via=":X_28_0" dir="l" state="m"/>
    <connection from=":X_28" to="X_R1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":X_9" to="X_R2" fromLane="0" toLane="0" via=":X_29_0" dir="t" state="m"/>
    <connection from=":X_29" to="X_R2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":X_10" to="X_R2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":X_11" to="X_T" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":X_12" to="X_R3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_12" to="X_R3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":X_14" to="X_R4" fromLane="0" toLane="0" via=":X_30_0" dir="L" state="m"/>
    <connection from=":X_30" to="X_R4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":X_15" to="X_R1" fromLane="0" toLane="1" via=":X_31_0" dir="t" state="m"/>
    <connection from=":X_31" to="X_R1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":X_16" to="X_R1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_17" to="X_R2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":X_18" to="X_T" fromLane="0" toLane="1" via=":X_32_0" dir="L" state="m"/>
    <connection from=":X_32" to="X_T" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":X_19" to="X_R3" fromLane="0" toLane="1" via=":X_33_0" dir="l" state="m"/>
    <connection from=":X_33" to="X_R3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":X_20" to="X_R4" fromLane="0" toLane="0" via=":X_34_0" dir="t" state="m"/>
    <connection from=":X_34" to="X_R4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":X_21" to="X_R4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":X_22" to="X_R1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_22" to="X_R1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":X_24" to="X_R2" fromLane="0" toLane="0" via=":X_35_0" dir="l" state="m"/>
    <connection from=":X_35" to="X_R2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":X_25" to="X_T" fromLane="0" toLane="1" via=":X_36_0" dir="l" state="m"/>
    <connection from=":X_36" to="X_T" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":X_26" to="X_R3" fromLane="0" toLane="1" via=":X_37_0" dir="t" state="m"/>
    <connection from=":X_37" to="X_R3" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
