<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-23T14:22:22.255286+00:00 by Eclipse SUMO netconvert 1.29.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmpk0c0nybv/n.nod.xml"/>
        <edge-files value="/tmp/tmpk0c0nybv/e.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/real_shaped/corridor/corridor.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-400.00,-300.00,1200.00,300.00" origBoundary="-400.00,-300.00,1200.00,300.00" projParameter="!"/>

    <edge id=":A_0" function="internal">
        <lane id=":A_0_0" index="0" speed="6.51" length="9.03" shape="-1.60,10.40 -1.95,7.95 -3.00,6.20 -4.75,5.15 -7.20,4.80"/>
    </edge>
    <edge id=":A_1" function="internal">
        <lane id=":A_1_0" index="0" speed="13.89" length="20.80" shape="-1.60,10.40 -1.60,-10.40"/>
    </edge>
    <edge id=":A_2" function="internal">
        <lane id=":A_2_0" index="0" speed="8.67" length="5.56" shape="-1.60,10.40 -1.05,5.15 -0.94,4.89"/>
    </edge>
    <edge id=":A_3" function="internal">
        <lane id=":A_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,10.40 -0.80,9.20"/>
    </edge>
    <edge id=":A_18" function="internal">
        <lane id=":A_18_0" index="0" speed="8.67" length="11.29" shape="-0.94,4.89 0.60,1.40 3.35,-0.85 7.20,-1.60"/>
    </edge>
    <edge id=":A_19" function="internal">
        <lane id=":A_19_0" index="0" speed="3.65" length="3.23" shape="-0.80,9.20 0.00,8.80 0.80,9.20 1.60,10.40"/>
    </edge>
    <edge id=":A_4" function="internal">
        <lane id=":A_4_0" index="0" speed="6.51" length="9.03" shape="7.20,4.80 4.75,5.15 3.00,6.20 1.95,7.95 1.60,10.40"/>
    </edge>
    <edge id=":A_5" function="internal">
        <lane id=":A_5_0" index="0" speed="13.89" length="14.40" shape="7.20,4.80 -7.20,4.80"/>
        <lane id=":A_5_1" index="1" speed="13.89" length="14.40" shape="7.20,1.60 -7.20,1.60"/>
    </edge>
    <edge id=":A_7" function="internal">
        <lane id=":A_7_0" index="0" speed="8.67" length="3.71" shape="7.20,1.60 3.56,0.89"/>
    </edge>
    <edge id=":A_8" function="internal">
        <lane id=":A_8_0" index="0" speed="3.65" length="1.44" shape="7.20,1.60 6.00,0.80"/>
    </edge>
    <edge id=":A_20" function="internal">
        <lane id=":A_20_0" index="0" speed="8.67" length="13.14" shape="3.56,0.89 3.35,0.85 0.60,-1.40 -1.05,-5.15 -1.60,-10.40"/>
    </edge>
    <edge id=":A_21" function="internal">
        <lane id=":A_21_0" index="0" speed="3.65" length="3.23" shape="6.00,0.80 5.60,-0.00 6.00,-0.80 7.20,-1.60"/>
    </edge>
    <edge id=":A_9" function="internal">
        <lane id=":A_9_0" index="0" speed="6.51" length="9.03" shape="1.60,-10.40 1.95,-7.95 3.00,-6.20 4.75,-5.15 7.20,-4.80"/>
    </edge>
    <edge id=":A_10" function="internal">
        <lane id=":A_10_0" index="0" speed="13.89" length="20.80" shape="1.60,-10.40 1.60,10.40"/>
    </edge>
    <edge id=":A_11" function="internal">
        <lane id=":A_11_0" index="0" speed="8.67" length="5.56" shape="1.60,-10.40 1.05,-5.15 0.94,-4.89"/>
    </edge>
    <edge id=":A_12" function="internal">
        <lane id=":A_12_0" index="0" speed="3.65" length="1.44" shape="1.60,-10.40 0.80,-9.20"/>
    </edge>
    <edge id=":A_22" function="internal">
        <lane id=":A_22_0" index="0" speed="8.67" length="11.29" shape="0.94,-4.89 -0.60,-1.40 -3.35,0.85 -7.20,1.60"/>
    </edge>
    <edge id=":A_23" function="internal">
        <lane id=":A_23_0" index="0" speed="3.65" length="3.23" shape="0.80,-9.20 0.00,-8.80 -0.80,-9.20 -1.60,-10.40"/>
    </edge>
    <edge id=":A_13" function="internal">
        <lane id=":A_13_0" index="0" speed="6.51" length="9.03" shape="-7.20,-4.80 -4.75,-5.15 -3.00,-6.20 -1.95,-7.95 -1.60,-10.40"/>
    </edge>
    <edge id=":A_14" function="internal">
        <lane id=":A_14_0" index="0" speed="13.89" length="14.40" shape="-7.20,-4.80 7.20,-4.80"/>
        <lane id=":A_14_1" index="1" speed="13.89" length="14.40" shape="-7.20,-1.60 7.20,-1.60"/>
    </edge>
    <edge id=":A_16" function="internal">
        <lane id=":A_16_0" index="0" speed="8.67" length="3.71" shape="-7.20,-1.60 -3.56,-0.89"/>
    </edge>
    <edge id=":A_17" function="internal">
        <lane id=":A_17_0" index="0" speed="3.65" length="1.44" shape="-7.20,-1.60 -6.00,-0.80"/>
    </edge>
    <edge id=":A_24" function="internal">
        <lane id=":A_24_0" index="0" speed="8.67" length="13.14" shape="-3.56,-0.89 -3.35,-0.85 -0.60,1.40 1.05,5.15 1.60,10.40"/>
    </edge>
    <edge id=":A_25" function="internal">
        <lane id=":A_25_0" index="0" speed="3.65" length="3.23" shape="-6.00,-0.80 -5.60,0.00 -6.00,0.80 -7.20,1.60"/>
    </edge>
    <edge id=":AN_0" function="internal">
        <lane id=":AN_0_0" index="0" speed="3.65" length="4.67" shape="1.60,300.00 0.80,301.20 0.00,301.60 -0.80,301.20 -1.60,300.00"/>
    </edge>
    <edge id=":AS_0" function="internal">
        <lane id=":AS_0_0" index="0" speed="3.65" length="4.67" shape="-1.60,-300.00 -0.80,-301.20 0.00,-301.60 0.80,-301.20 1.60,-300.00"/>
    </edge>
    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="6.51" length="9.03" shape="398.40,10.40 398.05,7.95 397.00,6.20 395.25,5.15 392.80,4.80"/>
    </edge>
    <edge id=":B_1" function="internal">
        <lane id=":B_1_0" index="0" speed="8.67" length="16.85" shape="398.40,10.40 398.95,5.15 400.60,1.40 403.35,-0.85 407.20,-1.60"/>
    </edge>
    <edge id=":B_2" function="internal">
        <lane id=":B_2_0" index="0" speed="3.65" length="1.44" shape="398.40,10.40 399.20,9.20"/>
    </edge>
    <edge id=":B_11" function="internal">
        <lane id=":B_11_0" index="0" speed="3.65" length="3.23" shape="399.20,9.20 400.00,8.80 400.80,9.20 401.60,10.40"/>
    </edge>
    <edge id=":B_3" function="internal">
        <lane id=":B_3_0" index="0" speed="6.51" length="9.03" shape="407.20,4.80 404.75,5.15 403.00,6.20 401.95,7.95 401.60,10.40"/>
    </edge>
    <edge id=":B_4" function="internal">
        <lane id=":B_4_0" index="0" speed="13.89" length="14.40" shape="407.20,4.80 392.80,4.80"/>
        <lane id=":B_4_1" index="1" speed="13.89" length="14.40" shape="407.20,1.60 392.80,1.60"/>
    </edge>
    <edge id=":B_6" function="internal">
        <lane id=":B_6_0" index="0" speed="3.65" length="1.44" shape="407.20,1.60 406.00,0.80"/>
    </edge>
    <edge id=":B_12" function="internal">
        <lane id=":B_12_0" index="0" speed="3.65" length="3.23" shape="406.00,0.80 405.60,0.00 406.00,-0.80 407.20,-1.60"/>
    </edge>
    <edge id=":B_7" function="internal">
        <lane id=":B_7_0" index="0" speed="13.89" length="14.40" shape="392.80,-4.80 407.20,-4.80"/>
        <lane id=":B_7_1" index="1" speed="13.89" length="14.40" shape="392.80,-1.60 407.20,-1.60"/>
    </edge>
    <edge id=":B_9" function="internal">
        <lane id=":B_9_0" index="0" speed="8.67" length="3.71" shape="392.80,-1.60 396.44,-0.89"/>
    </edge>
    <edge id=":B_10" function="internal">
        <lane id=":B_10_0" index="0" speed="3.65" length="1.44" shape="392.80,-1.60 394.00,-0.80"/>
    </edge>
    <edge id=":B_13" function="internal">
        <lane id=":B_13_0" index="0" speed="8.67" length="13.14" shape="396.44,-0.89 396.65,-0.85 399.40,1.40 401.05,5.15 401.60,10.40"/>
    </edge>
    <edge id=":B_14" function="internal">
        <lane id=":B_14_0" index="0" speed="3.65" length="3.23" shape="394.00,-0.80 394.40,0.00 394.00,0.80 392.80,1.60"/>
    </edge>
    <edge id=":BN_0" function="internal">
        <lane id=":BN_0_0" index="0" speed="3.65" length="4.67" shape="401.60,300.00 400.80,301.20 400.00,301.60 399.20,301.20 398.40,300.00"/>
    </edge>
    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="6.85" length="10.12" shape="798.40,11.73 798.05,8.70 797.00,6.53 795.25,5.23 792.80,4.80"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.89" length="22.13" shape="798.40,11.73 798.40,-10.40"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="10.28" length="4.09" shape="798.40,11.73 799.11,7.70"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="7.34" length="2.38" shape="798.40,11.73 799.15,9.46"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="3.65" length="1.44" shape="798.40,11.73 799.20,10.53"/>
    </edge>
    <edge id=":C_27" function="internal">
        <lane id=":C_27_0" index="0" speed="10.28" length="20.03" shape="799.11,7.70 799.43,5.90 802.53,1.73 807.70,-0.77 814.93,-1.60"/>
    </edge>
    <edge id=":C_28" function="internal">
        <lane id=":C_28_0" index="0" speed="7.34" length="16.44" shape="799.15,9.46 799.83,7.37 803.41,5.96 808.03,7.09 812.62,10.36"/>
    </edge>
    <edge id=":C_29" function="internal">
        <lane id=":C_29_0" index="0" speed="3.65" length="3.23" shape="799.20,10.53 800.00,10.13 800.80,10.53 801.60,11.73"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="6.18" length="12.88" shape="810.36,12.62 806.53,9.28 803.79,8.02 802.15,8.83 801.60,11.73"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" speed="13.89" length="19.72" shape="810.36,12.62 806.33,9.20 802.06,6.76 797.55,5.29 792.80,4.80"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" speed="13.89" length="26.58" shape="810.36,12.62 805.13,6.70 801.39,0.89 799.15,-4.81 798.40,-10.40"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" speed="7.50" length="19.73" shape="810.36,12.62 807.43,7.92 807.33,3.31 809.89,-0.20 814.93,-1.60"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" speed="3.65" length="1.44" shape="810.36,12.62 810.08,11.21"/>
    </edge>
    <edge id=":C_30" function="internal">
        <lane id=":C_30_0" index="0" speed="3.65" length="3.23" shape="810.08,11.21 810.36,10.36 811.21,10.08 812.62,10.36"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" speed="5.47" length="9.74" shape="814.93,4.80 811.83,5.15 810.42,6.19 810.68,7.93 812.62,10.36"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" speed="8.62" length="16.66" shape="814.93,4.80 809.10,5.23 804.93,6.53 802.43,8.70 801.60,11.73"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" speed="13.89" length="22.13" shape="814.93,4.80 792.80,4.80"/>
        <lane id=":C_12_1" index="1" speed="13.89" length="22.13" shape="814.93,1.60 792.80,1.60"/>
    </edge>
    <edge id=":C_14" function="internal">
        <lane id=":C_14_0" index="0" speed="10.08" length="6.83" shape="814.93,1.60 808.13,0.90"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" speed="3.65" length="1.44" shape="814.93,1.60 813.73,0.80"/>
    </edge>
    <edge id=":C_31" function="internal">
        <lane id=":C_31_0" index="0" speed="10.08" length="16.29" shape="808.13,0.90 807.70,0.85 802.53,-1.40 799.43,-5.15 798.40,-10.40"/>
    </edge>
    <edge id=":C_32" function="internal">
        <lane id=":C_32_0" index="0" speed="3.65" length="3.23" shape="813.73,0.80 813.33,0.00 813.73,-0.80 814.93,-1.60"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" speed="8.41" length="15.77" shape="801.60,-10.40 802.43,-7.95 804.93,-6.20 809.10,-5.15 814.93,-4.80"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" speed="13.89" length="24.07" shape="801.60,-10.40 802.29,-5.45 804.36,-0.34 807.80,4.93 812.62,10.36"/>
    </edge>
    <edge id=":C_18" function="internal">
        <lane id=":C_18_0" index="0" speed="13.89" length="22.13" shape="801.60,-10.40 801.60,11.73"/>
    </edge>
    <edge id=":C_19" function="internal">
        <lane id=":C_19_0" index="0" speed="8.67" length="5.56" shape="801.60,-10.40 801.05,-5.15 800.94,-4.89"/>
    </edge>
    <edge id=":C_20" function="internal">
        <lane id=":C_20_0" index="0" speed="3.65" length="1.44" shape="801.60,-10.40 800.80,-9.20"/>
    </edge>
    <edge id=":C_33" function="internal">
        <lane id=":C_33_0" index="0" speed="8.67" length="11.29" shape="800.94,-4.89 799.40,-1.40 796.65,0.85 792.80,1.60"/>
    </edge>
    <edge id=":C_34" function="internal">
        <lane id=":C_34_0" index="0" speed="3.65" length="3.23" shape="800.80,-9.20 800.00,-8.80 799.20,-9.20 798.40,-10.40"/>
    </edge>
    <edge id=":C_21" function="internal">
        <lane id=":C_21_0" index="0" speed="6.51" length="9.03" shape="792.80,-4.80 795.25,-5.15 797.00,-6.20 798.05,-7.95 798.40,-10.40"/>
    </edge>
    <edge id=":C_22" function="internal">
        <lane id=":C_22_0" index="0" speed="13.89" length="22.13" shape="792.80,-4.80 814.93,-4.80"/>
        <lane id=":C_22_1" index="1" speed="13.89" length="22.13" shape="792.80,-1.60 814.93,-1.60"/>
    </edge>
    <edge id=":C_24" function="internal">
        <lane id=":C_24_0" index="0" speed="13.89" length="4.06" shape="792.80,-1.60 796.80,-0.89"/>
    </edge>
    <edge id=":C_25" function="internal">
        <lane id=":C_25_0" index="0" speed="8.94" length="3.41" shape="792.80,-1.60 796.13,-0.88"/>
    </edge>
    <edge id=":C_26" function="internal">
        <lane id=":C_26_0" index="0" speed="3.65" length="1.44" shape="792.80,-1.60 794.00,-0.80"/>
    </edge>
    <edge id=":C_35" function="internal">
        <lane id=":C_35_0" index="0" speed="13.89" length="19.57" shape="796.80,-0.89 796.99,-0.85 801.69,1.39 806.90,5.13 812.62,10.36"/>
    </edge>
    <edge id=":C_36" function="internal">
        <lane id=":C_36_0" index="0" speed="8.94" length="14.58" shape="796.13,-0.88 796.65,-0.77 799.40,1.73 801.05,5.90 801.60,11.73"/>
    </edge>
    <edge id=":C_37" function="internal">
        <lane id=":C_37_0" index="0" speed="3.65" length="3.23" shape="794.00,-0.80 794.40,0.00 794.00,0.80 792.80,1.60"/>
    </edge>
    <edge id=":CN_0" function="internal">
        <lane id=":CN_0_0" index="0" speed="3.65" length="4.67" shape="801.60,300.00 800.80,301.20 800.00,301.60 799.20,301.20 798.40,300.00"/>
    </edge>
    <edge id=":CNE_0" function="internal">
        <lane id=":CNE_0_0" index="0" speed="3.65" length="4.67" shape="1051.13,248.87 1051.41,250.28 1051.13,251.13 1050.28,251.41 1048.87,251.13"/>
    </edge>
    <edge id=":CS_0" function="internal">
        <lane id=":CS_0_0" index="0" speed="3.65" length="4.67" shape="798.40,-300.00 799.20,-301.20 800.00,-301.60 800.80,-301.20 801.60,-300.00"/>
    </edge>
    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" speed="3.65" length="4.67" shape="1200.00,-1.60 1201.20,-0.80 1201.60,0.00 1201.20,0.80 1200.00,1.60"/>
    </edge>
    <edge id=":W_0" function="internal">
        <lane id=":W_0_0" index="0" speed="3.65" length="4.67" shape="-400.00,1.60 -401.20,0.80 -401.60,0.00 -401.20,-0.80 -400.00,-1.60"/>
    </edge>

    <edge id="AN_A" from="AN" to="A" priority="-1">
        <lane id="AN_A_0" index="0" speed="13.89" length="289.60" shape="-1.60,300.00 -1.60,10.40"/>
    </edge>
    <edge id="AS_A" from="AS" to="A" priority="-1">
        <lane id="AS_A_0" index="0" speed="13.89" length="289.60" shape="1.60,-300.00 1.60,-10.40"/>
    </edge>
    <edge id="A_AN" from="A" to="AN" priority="-1">
        <lane id="A_AN_0" index="0" speed="13.89" length="289.60" shape="1.60,10.40 1.60,300.00"/>
    </edge>
    <edge id="A_AS" from="A" to="AS" priority="-1">
        <lane id="A_AS_0" index="0" speed="13.89" length="289.60" shape="-1.60,-10.40 -1.60,-300.00"/>
    </edge>
    <edge id="A_B" from="A" to="B" priority="-1">
        <lane id="A_B_0" index="0" speed="13.89" length="385.60" shape="7.20,-4.80 392.80,-4.80"/>
        <lane id="A_B_1" index="1" speed="13.89" length="385.60" shape="7.20,-1.60 392.80,-1.60"/>
    </edge>
    <edge id="A_W" from="A" to="W" priority="-1">
        <lane id="A_W_0" index="0" speed="13.89" length="392.80" shape="-7.20,4.80 -400.00,4.80"/>
        <lane id="A_W_1" index="1" speed="13.89" length="392.80" shape="-7.20,1.60 -400.00,1.60"/>
    </edge>
    <edge id="BN_B" from="BN" to="B" priority="-1">
        <lane id="BN_B_0" index="0" speed="13.89" length="289.60" shape="398.40,300.00 398.40,10.40"/>
    </edge>
    <edge id="B_A" from="B" to="A" priority="-1">
        <lane id="B_A_0" index="0" speed="13.89" length="385.60" shape="392.80,4.80 7.20,4.80"/>
        <lane id="B_A_1" index="1" speed="13.89" length="385.60" shape="392.80,1.60 7.20,1.60"/>
    </edge>
    <edge id="B_BN" from="B" to="BN" priority="-1">
        <lane id="B_BN_0" index="0" speed="13.89" length="289.60" shape="401.60,10.40 401.60,300.00"/>
    </edge>
    <edge id="B_C" from="B" to="C" priority="-1">
        <lane id="B_C_0" index="0" speed="13.89" length="385.60" shape="407.20,-4.80 792.80,-4.80"/>
        <lane id="B_C_1" index="1" speed="13.89" length="385.60" shape="407.20,-1.60 792.80,-1.60"/>
    </edge>
    <edge id="CNE_C" from="CNE" to="C" priority="-1">
        <lane id="CNE_C_0" index="0" speed="13.89" length="337.30" shape="1048.87,251.13 810.36,12.62"/>
    </edge>
    <edge id="CN_C" from="CN" to="C" priority="-1">
        <lane id="CN_C_0" index="0" speed="13.89" length="288.27" shape="798.40,300.00 798.40,11.73"/>
    </edge>
    <edge id="CS_C" from="CS" to="C" priority="-1">
        <lane id="CS_C_0" index="0" speed="13.89" length="289.60" shape="801.60,-300.00 801.60,-10.40"/>
    </edge>
    <edge id="C_B" from="C" to="B" priority="-1">
        <lane id="C_B_0" index="0" speed="13.89" length="385.60" shape="792.80,4.80 407.20,4.80"/>
        <lane id="C_B_1" index="1" speed="13.89" length="385.60" shape="792.80,1.60 407.20,1.60"/>
    </edge>
    <edge id="C_CN" from="C" to="CN" priority="-1">
        <lane id="C_CN_0" index="0" speed="13.89" length="288.27" shape="801.60,11.73 801.60,300.00"/>
    </edge>
    <edge id="C_CNE" from="C" to="CNE" priority="-1">
        <lane id="C_CNE_0" index="0" speed="13.89" length="337.30" shape="812.62,10.36 1051.13,248.87"/>
    </edge>
    <edge id="C_CS" from="C" to="CS" priority="-1">
        <lane id="C_CS_0" index="0" speed="13.89" length="289.60" shape="798.40,-10.40 798.40,-300.00"/>
    </edge>
    <edge id="C_E" from="C" to="E" priority="-1">
        <lane id="C_E_0" index="0" speed="13.89" length="385.07" shape="814.93,-4.80 1200.00,-4.80"/>
        <lane id="C_E_1" index="1" speed="13.89" length="385.07" shape="814.93,-1.60 1200.00,-1.60"/>
    </edge>
    <edge id="E_C" from="E" to="C" priority="-1">
        <lane id="E_C_0" index="0" speed="13.89" length="385.07" shape="1200.00,4.80 814.93,4.80"/>
        <lane id="E_C_1" index="1" speed="13.89" length="385.07" shape="1200.00,1.60 814.93,1.60"/>
    </edge>
    <edge id="W_A" from="W" to="A" priority="-1">
        <lane id="W_A_0" index="0" speed="13.89" length="392.80" shape="-400.00,-4.80 -7.20,-4.80"/>
        <lane id="W_A_1" index="1" speed="13.89" length="392.80" shape="-400.00,-1.60 -7.20,-1.60"/>
    </edge>

    <tlLogic id="A" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGggrrrrGGGgg"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyy"/>
        <phase duration="42" state="GGggrrrrrGGggrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="B" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgGGgg"/>
        <phase duration="3"  state="rrrGyyyyyyy"/>
        <phase duration="42" state="GGgGrrrrrrr"/>
        <phase duration="3"  state="yyyGrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="24" state="rrrrrrrrrrGGGGggrrrrrGGGggg"/>
        <phase duration="3"  state="rrrrrrrrrryyyyggrrrrryyyggg"/>
        <phase duration="6"  state="rrrrrrrrrrrrrrGGrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrrrrrrryyrrrrrrrryyy"/>
        <phase duration="24" state="GGgggrrrrrrrrrrrGGGggrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrrrrrrryyyyyrrrrrr"/>
        <phase duration="24" state="rrrrrGGGGgGrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyyGrrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="A" type="traffic_light" x="0.00" y="0.00" incLanes="AN_A_0 B_A_0 B_A_1 AS_A_0 W_A_0 W_A_1" intLanes=":A_0_0 :A_1_0 :A_18_0 :A_19_0 :A_4_0 :A_5_0 :A_5_1 :A_20_0 :A_21_0 :A_9_0 :A_10_0 :A_22_0 :A_23_0 :A_13_0 :A_14_0 :A_14_1 :A_24_0 :A_25_0" shape="-3.20,10.40 3.20,10.40 3.64,8.18 4.20,7.40 4.98,6.84 5.98,6.51 7.20,6.40 7.20,-6.40 4.98,-6.84 4.20,-7.40 3.64,-8.18 3.31,-9.18 3.20,-10.40 -3.20,-10.40 -3.64,-8.18 -4.20,-7.40 -4.98,-6.84 -5.98,-6.51 -7.20,-6.40 -7.20,6.40 -4.98,6.84 -4.20,7.40 -3.64,8.18 -3.31,9.18">
        <request index="0"  response="000000000001100000" foes="000000000001100000" cont="0"/>
        <request index="1"  response="011110000011100000" foes="011111100011100000" cont="0"/>
        <request index="2"  response="011100010011100000" foes="011100010111100000" cont="1"/>
        <request index="3"  response="010000010000010000" foes="010000010000010000" cont="1"/>
        <request index="4"  response="000000000000000000" foes="010000010000001000" cont="0"/>
        <request index="5"  response="000000000000000100" foes="110000110000000111" cont="0"/>
        <request index="6"  response="000000100000000100" foes="110000110000000111" cont="0"/>
        <request index="7"  response="001110100000000100" foes="001111110000000110" cont="1"/>
        <request index="8"  response="001100000000000100" foes="001100000000000100" cont="1"/>
        <request index="9"  response="001100000000000000" foes="001100000000000000" cont="0"/>
        <request index="10" response="011100000011110000" foes="011100000011111100" cont="0"/>
        <request index="11" response="011100000011100010" foes="111100000011100010" cont="1"/>
        <request index="12" response="000010000010000010" foes="000010000010000010" cont="1"/>
        <request index="13" response="000000000000000000" foes="000001000010000010" cont="0"/>
        <request index="14" response="000000100000000000" foes="000000111110000110" cont="0"/>
        <request index="15" response="000000100000000100" foes="000000111110000110" cont="0"/>
        <request index="16" response="000000100001110100" foes="000000110001111110" cont="1"/>
        <request index="17" response="000000100001100000" foes="000000100001100000" cont="1"/>
    </junction>
    <junction id="AN" type="priority" x="0.00" y="300.00" incLanes="A_AN_0" intLanes=":AN_0_0" shape="0.00,300.00 3.20,300.00 0.00,300.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="AS" type="priority" x="0.00" y="-300.00" incLanes="A_AS_0" intLanes=":AS_0_0" shape="0.00,-300.00 -3.20,-300.00 0.00,-300.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="B" type="traffic_light" x="400.00" y="0.00" incLanes="BN_B_0 C_B_0 C_B_1 A_B_0 A_B_1" intLanes=":B_0_0 :B_1_0 :B_11_0 :B_3_0 :B_4_0 :B_4_1 :B_12_0 :B_7_0 :B_7_1 :B_13_0 :B_14_0" shape="396.80,10.40 403.20,10.40 403.64,8.18 404.20,7.40 404.98,6.84 405.98,6.51 407.20,6.40 407.20,-6.40 392.80,-6.40 392.80,6.40 395.02,6.84 395.80,7.40 396.36,8.18 396.69,9.18">
        <request index="0"  response="00000110000" foes="00000110000" cont="0"/>
        <request index="1"  response="01110110000" foes="01111110000" cont="0"/>
        <request index="2"  response="01000001000" foes="01000001000" cont="1"/>
        <request index="3"  response="00000000000" foes="01000000100" cont="0"/>
        <request index="4"  response="00000000000" foes="11000000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000011" cont="0"/>
        <request index="6"  response="00110000010" foes="00110000010" cont="1"/>
        <request index="7"  response="00000000000" foes="00001000010" cont="0"/>
        <request index="8"  response="00000000000" foes="00001000010" cont="0"/>
        <request index="9"  response="00000111000" foes="00000111110" cont="1"/>
        <request index="10" response="00000110000" foes="00000110000" cont="1"/>
    </junction>
    <junction id="BN" type="priority" x="400.00" y="300.00" incLanes="B_BN_0" intLanes=":BN_0_0" shape="400.00,300.00 403.20,300.00 400.00,300.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="C" type="traffic_light" x="800.00" y="0.00" incLanes="CN_C_0 CNE_C_0 E_C_0 E_C_1 CS_C_0 B_C_0 B_C_1" intLanes=":C_0_0 :C_1_0 :C_27_0 :C_28_0 :C_29_0 :C_5_0 :C_6_0 :C_7_0 :C_8_0 :C_30_0 :C_10_0 :C_11_0 :C_12_0 :C_12_1 :C_31_0 :C_32_0 :C_16_0 :C_17_0 :C_18_0 :C_33_0 :C_34_0 :C_21_0 :C_22_0 :C_22_1 :C_35_0 :C_36_0 :C_37_0" shape="796.80,11.73 803.20,11.73 803.87,10.17 804.71,10.23 805.88,10.85 807.39,12.02 809.23,13.75 813.75,9.23 812.63,7.66 812.63,7.11 813.02,6.71 813.78,6.48 814.93,6.40 814.93,-6.40 811.34,-6.51 808.41,-6.84 806.13,-7.40 804.50,-8.18 803.53,-9.18 803.20,-10.40 796.80,-10.40 796.36,-8.18 795.80,-7.40 795.02,-6.84 794.02,-6.51 792.80,-6.40 792.80,6.40 795.02,6.99 795.80,7.73 796.36,8.77 796.69,10.10">
        <request index="0"  response="000000000000011000000000000" foes="000000000000011000001000000" cont="0"/>
        <request index="1"  response="011111000000111000000000000" foes="011111110000111000011000000" cont="0"/>
        <request index="2"  response="011110001100111000000000000" foes="011110001101111000111000000" cont="1"/>
        <request index="3"  response="011000001100000110000000000" foes="011000001100000111111000000" cont="1"/>
        <request index="4"  response="010000001000000100000100000" foes="010000001000000100000100000" cont="1"/>
        <request index="5"  response="010000001000000100000000000" foes="010000001000000100000010000" cont="0"/>
        <request index="6"  response="010000001000011100000001111" foes="010000001000011100000001111" cont="0"/>
        <request index="7"  response="001111011000111100000001110" foes="011111111000111100000001110" cont="0"/>
        <request index="8"  response="001110000100111100000001100" foes="001110000101111100000001100" cont="0"/>
        <request index="9"  response="001000000100000010000001000" foes="001000000100000010000001000" cont="1"/>
        <request index="10" response="000000000000000000000001000" foes="001000000100000001000001000" cont="0"/>
        <request index="11" response="000000000000000000000001000" foes="011000001100000000111111000" cont="0"/>
        <request index="12" response="000000000000000000000000100" foes="111000011100000000111000111" cont="0"/>
        <request index="13" response="000000010000000000000000100" foes="111000011100000000111000111" cont="0"/>
        <request index="14" response="000111010000000000000000100" foes="000111111100000000110000110" cont="1"/>
        <request index="15" response="000110000000000000100000100" foes="000110000000000000100000100" cont="1"/>
        <request index="16" response="000110000000000000000000000" foes="000110000000000000000000000" cont="0"/>
        <request index="17" response="001110000000111110000000000" foes="001110000000111111100001100" cont="0"/>
        <request index="18" response="011110000000111100000000000" foes="011110000000111100011111100" cont="0"/>
        <request index="19" response="011110000000111000010000010" foes="111110000000111000010000010" cont="1"/>
        <request index="20" response="000001000000100000010000010" foes="000001000000100000010000010" cont="1"/>
        <request index="21" response="000000000000000000000000000" foes="000000100000100000010000010" cont="0"/>
        <request index="22" response="000000010000000000000000000" foes="000000011111100000110000110" cont="0"/>
        <request index="23" response="000000010000000000000000100" foes="000000011111100000110000110" cont="0"/>
        <request index="24" response="000000010000011110000001100" foes="000000011100011111110001110" cont="1"/>
        <request index="25" response="000000010000011100010001100" foes="000000011000011100011111110" cont="1"/>
        <request index="26" response="000000010000011000000000000" foes="000000010000011000000000000" cont="1"/>
    </junction>
    <junction id="CN" type="priority" x="800.00" y="300.00" incLanes="C_CN_0" intLanes=":CN_0_0" shape="800.00,300.00 803.20,300.00 800.00,300.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="CNE" type="priority" x="1050.00" y="250.00" incLanes="C_CNE_0" intLanes=":CNE_0_0" shape="1050.00,250.00 1052.26,247.74 1050.00,250.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="CS" type="priority" x="800.00" y="-300.00" incLanes="C_CS_0" intLanes=":CS_0_0" shape="800.00,-300.00 796.80,-300.00 800.00,-300.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="E" type="priority" x="1200.00" y="0.00" incLanes="C_E_0 C_E_1" intLanes=":E_0_0" shape="1200.00,0.00 1200.00,-6.40 1200.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="W" type="priority" x="-400.00" y="0.00" incLanes="A_W_0 A_W_1" intLanes=":W_0_0" shape="-400.00,0.00 -400.00,6.40 -400.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":A_18_0" type="internal" x="-0.94" y="4.89" incLanes=":A_2_0 AS_A_0" intLanes=":A_5_0 :A_5_1 :A_7_0 :A_8_0 :A_9_0 :A_10_0 :A_14_0 :A_14_1 :A_16_0"/>
    <junction id=":A_19_0" type="internal" x="-0.80" y="9.20" incLanes=":A_3_0 AS_A_0 B_A_0 W_A_1" intLanes=":A_4_0 :A_10_0 :A_16_0"/>
    <junction id=":A_20_0" type="internal" x="3.56" y="0.89" incLanes=":A_7_0 W_A_0 W_A_1" intLanes=":A_1_0 :A_2_0 :A_10_0 :A_11_0 :A_12_0 :A_13_0 :A_14_0 :A_14_1"/>
    <junction id=":A_21_0" type="internal" x="6.00" y="0.80" incLanes=":A_8_0 AN_A_0 AS_A_0 W_A_0 W_A_1" intLanes=":A_2_0 :A_9_0 :A_14_0 :A_14_1"/>
    <junction id=":A_22_0" type="internal" x="0.94" y="-4.89" incLanes=":A_11_0 AN_A_0" intLanes=":A_0_0 :A_1_0 :A_5_0 :A_5_1 :A_7_0 :A_14_0 :A_14_1 :A_16_0 :A_17_0"/>
    <junction id=":A_23_0" type="internal" x="0.80" y="-9.20" incLanes=":A_12_0 AN_A_0 B_A_1 W_A_0" intLanes=":A_1_0 :A_7_0 :A_13_0"/>
    <junction id=":A_24_0" type="internal" x="-3.56" y="-0.89" incLanes=":A_16_0 B_A_0 B_A_1" intLanes=":A_1_0 :A_2_0 :A_3_0 :A_4_0 :A_5_0 :A_5_1 :A_10_0 :A_11_0"/>
    <junction id=":A_25_0" type="internal" x="-6.00" y="-0.80" incLanes=":A_17_0 AN_A_0 AS_A_0 B_A_0 B_A_1" intLanes=":A_0_0 :A_5_0 :A_5_1 :A_11_0"/>
    <junction id=":B_11_0" type="internal" x="399.20" y="9.20" incLanes=":B_2_0 A_B_1 C_B_0" intLanes=":B_3_0 :B_9_0"/>
    <junction id=":B_12_0" type="internal" x="406.00" y="0.80" incLanes=":B_6_0 A_B_0 A_B_1 BN_B_0" intLanes=":B_1_0 :B_7_0 :B_7_1"/>
    <junction id=":B_13_0" type="internal" x="396.44" y="-0.89" incLanes=":B_9_0 C_B_0 C_B_1" intLanes=":B_1_0 :B_2_0 :B_3_0 :B_4_0 :B_4_1"/>
    <junction id=":B_14_0" type="internal" x="394.00" y="-0.80" incLanes=":B_10_0 BN_B_0 C_B_0 C_B_1" intLanes=":B_0_0 :B_4_0 :B_4_1"/>
    <junction id=":C_27_0" type="internal" x="799.11" y="7.70" incLanes=":C_2_0 CS_C_0" intLanes=":C_6_0 :C_7_0 :C_8_0 :C_12_0 :C_12_1 :C_14_0 :C_15_0 :C_16_0 :C_17_0 :C_18_0 :C_22_0 :C_22_1 :C_24_0 :C_25_0"/>
    <junction id=":C_28_0" type="internal" x="799.15" y="9.46" incLanes=":C_3_0 CS_C_0" intLanes=":C_6_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_11_0 :C_17_0 :C_18_0 :C_24_0 :C_25_0"/>
    <junction id=":C_29_0" type="internal" x="799.20" y="10.53" incLanes=":C_4_0 B_C_1 CNE_C_0 CS_C_0 E_C_0" intLanes=":C_5_0 :C_11_0 :C_18_0 :C_25_0"/>
    <junction id=":C_30_0" type="internal" x="810.08" y="11.21" incLanes=":C_9_0 B_C_1 CN_C_0 CS_C_0 E_C_0" intLanes=":C_3_0 :C_10_0 :C_17_0 :C_24_0"/>
    <junction id=":C_31_0" type="internal" x="808.13" y="0.90" incLanes=":C_14_0 B_C_0 B_C_1" intLanes=":C_1_0 :C_2_0 :C_7_0 :C_8_0 :C_17_0 :C_18_0 :C_19_0 :C_20_0 :C_21_0 :C_22_0 :C_22_1"/>
    <junction id=":C_32_0" type="internal" x="813.73" y="0.80" incLanes=":C_15_0 B_C_0 B_C_1 CNE_C_0 CN_C_0 CS_C_0" intLanes=":C_2_0 :C_8_0 :C_16_0 :C_22_0 :C_22_1"/>
    <junction id=":C_33_0" type="internal" x="800.94" y="-4.89" incLanes=":C_19_0 CN_C_0" intLanes=":C_0_0 :C_1_0 :C_6_0 :C_7_0 :C_12_0 :C_12_1 :C_14_0 :C_22_0 :C_22_1 :C_24_0 :C_25_0 :C_26_0"/>
    <junction id=":C_34_0" type="internal" x="800.80" y="-9.20" incLanes=":C_20_0 B_C_0 CNE_C_0 CN_C_0 E_C_1" intLanes=":C_1_0 :C_7_0 :C_14_0 :C_21_0"/>
    <junction id=":C_35_0" type="internal" x="796.80" y="-0.89" incLanes=":C_24_0 E_C_0 E_C_1" intLanes=":C_1_0 :C_2_0 :C_3_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_11_0 :C_12_0 :C_12_1 :C_17_0 :C_18_0 :C_19_0"/>
    <junction id=":C_36_0" type="internal" x="796.13" y="-0.88" incLanes=":C_25_0 E_C_0 E_C_1" intLanes=":C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_5_0 :C_6_0 :C_11_0 :C_12_0 :C_12_1 :C_18_0 :C_19_0"/>
    <junction id=":C_37_0" type="internal" x="794.00" y="-0.80" incLanes=":C_26_0 CNE_C_0 CN_C_0 CS_C_0 E_C_0 E_C_1" intLanes=":C_0_0 :C_6_0 :C_12_0 :C_12_1 :C_19_0"/>

    <connection from="AN_A" to="A_W" fromLane="0" toLane="0" via=":A_0_0" tl="A" linkIndex="0" dir="r" state="o"/>
    <connection from="AN_A" to="A_AS" fromLane="0" toLane="0" via=":A_1_0" tl="A" linkIndex="1" dir="s" state="o"/>
    <connection from="AN_A" to="A_B" fromLane="0" toLane="1" via=":A_2_0" tl="A" linkIndex="2" dir="l" state="o"/>
    <connection from="AN_A" to="A_AN" fromLane="0" toLane="0" via=":A_3_0" tl="A" linkIndex="3" dir="t" state="o"/>
    <connection from="AS_A" to="A_B" fromLane="0" toLane="0" via=":A_9_0" tl="A" linkIndex="9" dir="r" state="o"/>
    <connection from="AS_A" to="A_AN" fromLane="0" toLane="0" via=":A_10_0" tl="A" linkIndex="10" dir="s" state="o"/>
    <connection from="AS_A" to="A_W" fromLane="0" toLane="1" via=":A_11_0" tl="A" linkIndex="11" dir="l" state="o"/>
    <connection from="AS_A" to="A_AS" fromLane="0" toLane="0" via=":A_12_0" tl="A" linkIndex="12" dir="t" state="o"/>
    <connection from="A_AN" to="AN_A" fromLane="0" toLane="0" via=":AN_0_0" dir="t" state="M"/>
    <connection from="A_AS" to="AS_A" fromLane="0" toLane="0" via=":AS_0_0" dir="t" state="M"/>
    <connection from="A_B" to="B_C" fromLane="0" toLane="0" via=":B_7_0" tl="B" linkIndex="7" dir="s" state="O"/>
    <connection from="A_B" to="B_C" fromLane="1" toLane="1" via=":B_7_1" tl="B" linkIndex="8" dir="s" state="O"/>
    <connection from="A_B" to="B_BN" fromLane="1" toLane="0" via=":B_9_0" tl="B" linkIndex="9" dir="l" state="o"/>
    <connection from="A_B" to="B_A" fromLane="1" toLane="1" via=":B_10_0" tl="B" linkIndex="10" dir="t" state="o"/>
    <connection from="A_W" to="W_A" fromLane="1" toLane="1" via=":W_0_0" dir="t" state="M"/>
    <connection from="BN_B" to="B_A" fromLane="0" toLane="0" via=":B_0_0" tl="B" linkIndex="0" dir="r" state="o"/>
    <connection from="BN_B" to="B_C" fromLane="0" toLane="1" via=":B_1_0" tl="B" linkIndex="1" dir="l" state="o"/>
    <connection from="BN_B" to="B_BN" fromLane="0" toLane="0" via=":B_2_0" tl="B" linkIndex="2" dir="t" state="o"/>
    <connection from="B_A" to="A_AN" fromLane="0" toLane="0" via=":A_4_0" tl="A" linkIndex="4" dir="r" state="O"/>
    <connection from="B_A" to="A_W" fromLane="0" toLane="0" via=":A_5_0" tl="A" linkIndex="5" dir="s" state="O"/>
    <connection from="B_A" to="A_W" fromLane="1" toLane="1" via=":A_5_1" tl="A" linkIndex="6" dir="s" state="O"/>
    <connection from="B_A" to="A_AS" fromLane="1" toLane="0" via=":A_7_0" tl="A" linkIndex="7" dir="l" state="o"/>
    <connection from="B_A" to="A_B" fromLane="1" toLane="1" via=":A_8_0" tl="A" linkIndex="8" dir="t" state="o"/>
    <connection from="B_BN" to="BN_B" fromLane="0" toLane="0" via=":BN_0_0" dir="t" state="M"/>
    <connection from="B_C" to="C_CS" fromLane="0" toLane="0" via=":C_21_0" tl="C" linkIndex="21" dir="r" state="O"/>
    <connection from="B_C" to="C_E" fromLane="0" toLane="0" via=":C_22_0" tl="C" linkIndex="22" dir="s" state="O"/>
    <connection from="B_C" to="C_E" fromLane="1" toLane="1" via=":C_22_1" tl="C" linkIndex="23" dir="s" state="O"/>
    <connection from="B_C" to="C_CNE" fromLane="1" toLane="0" via=":C_24_0" tl="C" linkIndex="24" dir="L" state="o"/>
    <connection from="B_C" to="C_CN" fromLane="1" toLane="0" via=":C_25_0" tl="C" linkIndex="25" dir="l" state="o"/>
    <connection from="B_C" to="C_B" fromLane="1" toLane="1" via=":C_26_0" tl="C" linkIndex="26" dir="t" state="o"/>
    <connection from="CNE_C" to="C_CN" fromLane="0" toLane="0" via=":C_5_0" tl="C" linkIndex="5" dir="r" state="o"/>
    <connection from="CNE_C" to="C_B" fromLane="0" toLane="0" via=":C_6_0" tl="C" linkIndex="6" dir="R" state="o"/>
    <connection from="CNE_C" to="C_CS" fromLane="0" toLane="0" via=":C_7_0" tl="C" linkIndex="7" dir="L" state="o"/>
    <connection from="CNE_C" to="C_E" fromLane="0" toLane="1" via=":C_8_0" tl="C" linkIndex="8" dir="l" state="o"/>
    <connection from="CNE_C" to="C_CNE" fromLane="0" toLane="0" via=":C_9_0" tl="C" linkIndex="9" dir="t" state="o"/>
    <connection from="CN_C" to="C_B" fromLane="0" toLane="0" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="o"/>
    <connection from="CN_C" to="C_CS" fromLane="0" toLane="0" via=":C_1_0" tl="C" linkIndex="1" dir="s" state="o"/>
    <connection from="CN_C" to="C_E" fromLane="0" toLane="1" via=":C_2_0" tl="C" linkIndex="2" dir="L" state="o"/>
    <connection from="CN_C" to="C_CNE" fromLane="0" toLane="0" via=":C_3_0" tl="C" linkIndex="3" dir="l" state="o"/>
    <connection from="CN_C" to="C_CN" fromLane="0" toLane="0" via=":C_4_0" tl="C" linkIndex="4" dir="t" state="o"/>
    <connection from="CS_C" to="C_E" fromLane="0" toLane="0" via=":C_16_0" tl="C" linkIndex="16" dir="r" state="o"/>
    <connection from="CS_C" to="C_CNE" fromLane="0" toLane="0" via=":C_17_0" tl="C" linkIndex="17" dir="R" state="o"/>
    <connection from="CS_C" to="C_CN" fromLane="0" toLane="0" via=":C_18_0" tl="C" linkIndex="18" dir="s" state="o"/>
    <connection from="CS_C" to="C_B" fromLane="0" toLane="1" via=":C_19_0" tl="C" linkIndex="19" dir="l" state="o"/>
    <connection from="CS_C" to="C_CS" fromLane="0" toLane="0" via=":C_20_0" tl="C" linkIndex="20" dir="t" state="o"/>
    <connection from="C_B" to="B_BN" fromLane="0" toLane="0" via=":B_3_0" tl="B" linkIndex="3" dir="r" state="O"/>
    <connection from="C_B" to="B_A" fromLane="0" toLane="0" via=":B_4_0" tl="B" linkIndex="4" dir="s" state="O"/>
    <connection from="C_B" to="B_A" fromLane="1" toLane="1" via=":B_4_1" tl="B" linkIndex="5" dir="s" state="O"/>
    <connection from="C_B" to="B_C" fromLane="1" toLane="1" via=":B_6_0" tl="B" linkIndex="6" dir="t" state="o"/>
    <connection from="C_CN" to="CN_C" fromLane="0" toLane="0" via=":CN_0_0" dir="t" state="M"/>
    <connection from="C_CNE" to="CNE_C" fromLane="0" toLane="0" via=":CNE_0_0" dir="t" state="M"/>
    <connection from="C_CS" to="CS_C" fromLane="0" toLane="0" via=":CS_0_0" dir="t" state="M"/>
    <connection from="C_E" to="E_C" fromLane="1" toLane="1" via=":E_0_0" dir="t" state="M"/>
    <connection from="E_C" to="C_CNE" fromLane="0" toLane="0" via=":C_10_0" tl="C" linkIndex="10" dir="r" state="O"/>
    <connection from="E_C" to="C_CN" fromLane="0" toLane="0" via=":C_11_0" tl="C" linkIndex="11" dir="R" state="O"/>
    <connection from="E_C" to="C_B" fromLane="0" toLane="0" via=":C_12_0" tl="C" linkIndex="12" dir="s" state="O"/>
    <connection from="E_C" to="C_B" fromLane="1" toLane="1" via=":C_12_1" tl="C" linkIndex="13" dir="s" state="O"/>
    <connection from="E_C" to="C_CS" fromLane="1" toLane="0" via=":C_14_0" tl="C" linkIndex="14" dir="l" state="o"/>
    <connection from="E_C" to="C_E" fromLane="1" toLane="1" via=":C_15_0" tl="C" linkIndex="15" dir="t" state="o"/>
    <connection from="W_A" to="A_AS" fromLane="0" toLane="0" via=":A_13_0" tl="A" linkIndex="13" dir="r" state="O"/>
    <connection from="W_A" to="A_B" fromLane="0" toLane="0" via=":A_14_0" tl="A" linkIndex="14" dir="s" state="O"/>
    <connection from="W_A" to="A_B" fromLane="1" toLane="1" via=":A_14_1" tl="A" linkIndex="15" dir="s" state="O"/>
    <connection from="W_A" to="A_AN" fromLane="1" toLane="0" via=":A_16_0" tl="A" linkIndex="16" dir="l" state="o"/>
    <connection from="W_A" to="A_W" fromLane="1" toLane="1" via=":A_17_0" tl="A" linkIndex="17" dir="t" state="o"/>

    <connection from=":A_0" to="A_W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_1" to="A_AS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_2" to="A_B" fromLane="0" toLane="1" via=":A_18_0" dir="l" state="m"/>
    <connection from=":A_18" to="A_B" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A_3" to="A_AN" fromLane="0" toLane="0" via=":A_19_0" dir="t" state="m"/>
    <connection from=":A_19" to="A_AN" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A_4" to="A_AN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_5" to="A_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_5" to="A_W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A_7" to="A_AS" fromLane="0" toLane="0" via=":A_20_0" dir="l" state="m"/>
    <connection from=":A_20" to="A_AS" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A_8" to="A_B" fromLane="0" toLane="1" via=":A_21_0" dir="t" state="m"/>
    <connection from=":A_21" to="A_B" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A_9" to="A_B" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_10" to="A_AN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_11" to="A_W" fromLane="0" toLane="1" via=":A_22_0" dir="l" state="m"/>
    <connection from=":A_22" to="A_W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A_12" to="A_AS" fromLane="0" toLane="0" via=":A_23_0" dir="t" state="m"/>
    <connection from=":A_23" to="A_AS" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A_13" to="A_AS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_14" to="A_B" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_14" to="A_B" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A_16" to="A_AN" fromLane="0" toLane="0" via=":A_24_0" dir="l" state="m"/>
    <connection from=":A_24" to="A_AN" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A_17" to="A_W" fromLane="0" toLane="1" via=":A_25_0" dir="t" state="m"/>
    <connection from=":A_25" to="A_W" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":AN_0" to="AN_A" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":AS_0" to="AS_A" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B_0" to="B_A" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_1" to="B_C" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B_2" to="B_BN" fromLane="0" toLane="0" via=":B_11_0" dir="t" state="m"/>
    <connection from=":B_11" to="B_BN" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B_3" to="B_BN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_4" to="B_A" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_4" to="B_A" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B_6" to="B_C" fromLane="0" toLane="1" via=":B_12_0" dir="t" state="m"/>
    <connection from=":B_12" to="B_C" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B_7" to="B_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_7" to="B_C" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B_9" to="B_BN" fromLane="0" toLane="0" via=":B_13_0" dir="l" state="m"/>
    <connection from=":B_13" to="B_BN" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B_10" to="B_A" fromLane="0" toLane="1" via=":B_14_0" dir="t" state="m"/>
    <connection from=":B_14" to="B_A" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":BN_0" to="BN_B" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C_0" to="C_B" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="C_CS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_2" to="C_E" fromLane="0" toLane="1" via=":C_27_0" dir="L" state="m"/>
    <connection from=":C_27" to="C_E" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C_3" to="C_CNE" fromLane="0" toLane="0" via=":C_28_0" dir="l" state="m"/>
    <connection from=":C_28" to="C_CNE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_4" to="C_CN" fromLane="0" toLane="0" via=":C_29_0" dir="t" state="m"/>
    <connection from=":C_29" to="C_CN" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C_5" to="C_CN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_6" to="C_B" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C_7" to="C_CS" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C_8" to="C_E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_9" to="C_CNE" fromLane="0" toLane="0" via=":C_30_0" dir="t" state="m"/>
    <connection from=":C_30" to="C_CNE" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C_10" to="C_CNE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_11" to="C_CN" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C_12" to="C_B" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_12" to="C_B" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_14" to="C_CS" fromLane="0" toLane="0" via=":C_31_0" dir="l" state="m"/>
    <connection from=":C_31" to="C_CS" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_15" to="C_E" fromLane="0" toLane="1" via=":C_32_0" dir="t" state="m"/>
    <connection from=":C_32" to="C_E" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C_16" to="C_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_17" to="C_CNE" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C_18" to="C_CN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_19" to="C_B" fromLane="0" toLane="1" via=":C_33_0" dir="l" state="m"/>
    <connection from=":C_33" to="C_B" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_20" to="C_CS" fromLane="0" toLane="0" via=":C_34_0" dir="t" state="m"/>
    <connection from=":C_34" to="C_CS" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C_21" to="C_CS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_22" to="C_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_22" to="C_E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_24" to="C_CNE" fromLane="0" toLane="0" via=":C_35_0" dir="L" state="m"/>
    <connection from=":C_35" to="C_CNE" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C_25" to="C_CN" fromLane="0" toLane="0" via=":C_36_0" dir="l" state="m"/>
    <connection from=":C_36" to="C_CN" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_26" to="C_B" fromLane="0" toLane="1" via=":C_37_0" dir="t" state="m"/>
    <connection from=":C_37" to="C_B" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":CN_0" to="CN_C" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":CNE_0" to="CNE_C" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":CS_0" to="CS_C" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":E_0" to="E_C" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":W_0" to="W_A" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
