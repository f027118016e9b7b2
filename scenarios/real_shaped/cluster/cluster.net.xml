<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-23T14:22:22.751682+00:00 by Eclipse SUMO netconvert 1.29.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmph3nktw8n/n.nod.xml"/>
        <edge-files value="/tmp/tmph3nktw8n/e.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/real_shaped/cluster/cluster.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.join value="true"/>
        <tls.join-dist value="30"/>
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

    <location netOffset="0.00,0.00" convBoundary="-500.00,-300.00,900.00,300.00" origBoundary="-500.00,-300.00,900.00,300.00" projParameter="!"/>

    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" speed="3.65" length="4.67" shape="900.00,-1.60 901.20,-0.80 901.60,0.00 901.20,0.80 900.00,1.60"/>
    </edge>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="13.89" length="13.74" shape="-1.60,13.84 -1.60,0.10"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="7.51" length="2.44" shape="-1.60,13.84 -1.04,11.47"/>
    </edge>
    <edge id=":J1_2" function="internal">
        <lane id=":J1_2_0" index="0" speed="3.65" length="1.44" shape="-1.60,13.84 -0.80,12.64"/>
    </edge>
    <edge id=":J1_10" function="internal">
        <lane id=":J1_10_0" index="0" speed="7.51" length="9.48" shape="-1.04,11.47 0.66,9.71 3.48,8.56 7.43,8.03"/>
    </edge>
    <edge id=":J1_11" function="internal">
        <lane id=":J1_11_0" index="0" speed="3.65" length="3.23" shape="-0.80,12.64 0.00,12.24 0.80,12.64 1.60,13.84"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="6.23" length="8.51" shape="1.60,0.10 1.95,2.28 3.02,3.79 4.79,4.64 7.27,4.83"/>
    </edge>
    <edge id=":J1_4" function="internal">
        <lane id=":J1_4_0" index="0" speed="13.89" length="13.74" shape="1.60,0.10 1.60,13.84"/>
    </edge>
    <edge id=":J1_5" function="internal">
        <lane id=":J1_5_0" index="0" speed="3.65" length="1.44" shape="1.60,0.10 0.80,1.30"/>
    </edge>
    <edge id=":J1_12" function="internal">
        <lane id=":J1_12_0" index="0" speed="3.65" length="3.23" shape="0.80,1.30 -0.00,1.70 -0.80,1.30 -1.60,0.10"/>
    </edge>
    <edge id=":J1_6" function="internal">
        <lane id=":J1_6_0" index="0" speed="6.23" length="8.51" shape="-7.27,4.83 -4.79,4.64 -3.02,3.79 -1.95,2.28 -1.60,0.10"/>
    </edge>
    <edge id=":J1_7" function="internal">
        <lane id=":J1_7_0" index="0" speed="13.89" length="14.72" shape="-7.27,4.83 -2.96,5.03 0.00,5.10 2.96,5.03 7.27,4.83"/>
        <lane id=":J1_7_1" index="1" speed="13.89" length="14.72" shape="-7.43,8.03 -3.02,8.24 0.00,8.30 3.02,8.24 7.43,8.03"/>
    </edge>
    <edge id=":J1_9" function="internal">
        <lane id=":J1_9_0" index="0" speed="7.51" length="11.92" shape="-7.43,8.03 -3.48,8.56 -0.66,9.71 1.04,11.47 1.60,13.84"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="6.23" length="8.51" shape="-1.60,-0.10 -1.95,-2.28 -3.02,-3.79 -4.79,-4.64 -7.27,-4.83"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="13.89" length="13.74" shape="-1.60,-0.10 -1.60,-13.84"/>
    </edge>
    <edge id=":J2_2" function="internal">
        <lane id=":J2_2_0" index="0" speed="3.65" length="1.44" shape="-1.60,-0.10 -0.80,-1.30"/>
    </edge>
    <edge id=":J2_10" function="internal">
        <lane id=":J2_10_0" index="0" speed="3.65" length="3.23" shape="-0.80,-1.30 0.00,-1.70 0.80,-1.30 1.60,-0.10"/>
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" speed="6.23" length="8.51" shape="7.27,-4.83 4.79,-4.64 3.02,-3.79 1.95,-2.28 1.60,-0.10"/>
    </edge>
    <edge id=":J2_4" function="internal">
        <lane id=":J2_4_0" index="0" speed="13.89" length="14.72" shape="7.27,-4.83 2.96,-5.03 -0.00,-5.10 -2.96,-5.03 -7.27,-4.83"/>
        <lane id=":J2_4_1" index="1" speed="13.89" length="14.72" shape="7.43,-8.03 3.02,-8.24 -0.00,-8.30 -3.02,-8.24 -7.43,-8.03"/>
    </edge>
    <edge id=":J2_6" function="internal">
        <lane id=":J2_6_0" index="0" speed="7.51" length="11.92" shape="7.43,-8.03 3.48,-8.56 0.66,-9.71 -1.04,-11.47 -1.60,-13.84"/>
    </edge>
    <edge id=":J2_7" function="internal">
        <lane id=":J2_7_0" index="0" speed="13.89" length="13.74" shape="1.60,-13.84 1.60,-0.10"/>
    </edge>
    <edge id=":J2_8" function="internal">
        <lane id=":J2_8_0" index="0" speed="7.51" length="2.44" shape="1.60,-13.84 1.04,-11.47"/>
    </edge>
    <edge id=":J2_9" function="internal">
        <lane id=":J2_9_0" index="0" speed="3.65" length="1.44" shape="1.60,-13.84 0.80,-12.64"/>
    </edge>
    <edge id=":J2_11" function="internal">
        <lane id=":J2_11_0" index="0" speed="7.51" length="9.48" shape="1.04,-11.47 -0.66,-9.71 -3.48,-8.56 -7.43,-8.03"/>
    </edge>
    <edge id=":J2_12" function="internal">
        <lane id=":J2_12_0" index="0" speed="3.65" length="3.23" shape="0.80,-12.64 0.00,-12.24 -0.80,-12.64 -1.60,-13.84"/>
    </edge>
    <edge id=":K_0" function="internal">
        <lane id=":K_0_0" index="0" speed="5.61" length="11.92" shape="502.47,17.61 501.23,13.65 500.00,12.33 498.77,13.65 497.53,17.61"/>
    </edge>
    <edge id=":K_1" function="internal">
        <lane id=":K_1_0" index="0" speed="9.92" length="18.44" shape="502.47,17.61 500.64,12.01 498.16,8.00 495.02,5.60 491.22,4.80"/>
    </edge>
    <edge id=":K_2" function="internal">
        <lane id=":K_2_0" index="0" speed="13.89" length="28.33" shape="502.47,17.61 501.35,11.89 500.01,3.66 498.88,-4.60 498.40,-10.40"/>
    </edge>
    <edge id=":K_3" function="internal">
        <lane id=":K_3_0" index="0" speed="9.41" length="9.99" shape="502.47,17.61 501.18,9.21 501.33,7.73"/>
    </edge>
    <edge id=":K_4" function="internal">
        <lane id=":K_4_0" index="0" speed="3.65" length="1.44" shape="502.47,17.61 502.97,16.26"/>
    </edge>
    <edge id=":K_27" function="internal">
        <lane id=":K_27_0" index="0" speed="9.41" length="13.56" shape="501.33,7.73 501.80,3.20 504.34,-0.40 508.78,-1.60"/>
    </edge>
    <edge id=":K_28" function="internal">
        <lane id=":K_28_0" index="0" speed="3.65" length="3.23" shape="502.97,16.26 503.66,15.69 504.53,15.90 505.58,16.89"/>
    </edge>
    <edge id=":K_5" function="internal">
        <lane id=":K_5_0" index="0" speed="7.46" length="14.35" shape="508.78,4.80 506.32,5.56 504.97,7.82 504.73,11.60 505.58,16.89"/>
    </edge>
    <edge id=":K_6" function="internal">
        <lane id=":K_6_0" index="0" speed="9.92" length="18.44" shape="508.78,4.80 504.98,5.60 501.84,8.00 499.36,12.01 497.53,17.61"/>
    </edge>
    <edge id=":K_7" function="internal">
        <lane id=":K_7_0" index="0" speed="13.89" length="17.56" shape="508.78,4.80 491.22,4.80"/>
        <lane id=":K_7_1" index="1" speed="13.89" length="17.56" shape="508.78,1.60 491.22,1.60"/>
    </edge>
    <edge id=":K_9" function="internal">
        <lane id=":K_9_0" index="0" speed="8.96" length="4.37" shape="508.78,1.60 504.47,0.89"/>
    </edge>
    <edge id=":K_10" function="internal">
        <lane id=":K_10_0" index="0" speed="3.65" length="1.44" shape="508.78,1.60 507.58,0.80"/>
    </edge>
    <edge id=":K_29" function="internal">
        <lane id=":K_29_0" index="0" speed="8.96" length="13.70" shape="504.47,0.89 504.24,0.85 500.99,-1.40 499.05,-5.15 498.40,-10.40"/>
    </edge>
    <edge id=":K_30" function="internal">
        <lane id=":K_30_0" index="0" speed="3.65" length="3.23" shape="507.58,0.80 507.18,0.00 507.58,-0.80 508.78,-1.60"/>
    </edge>
    <edge id=":K_11" function="internal">
        <lane id=":K_11_0" index="0" speed="6.92" length="10.34" shape="501.60,-10.40 502.05,-7.95 503.39,-6.20 505.64,-5.15 508.78,-4.80"/>
    </edge>
    <edge id=":K_12" function="internal">
        <lane id=":K_12_0" index="0" speed="13.89" length="27.60" shape="501.60,-10.40 502.06,-4.71 503.17,3.29 504.48,11.27 505.58,16.89"/>
    </edge>
    <edge id=":K_13" function="internal">
        <lane id=":K_13_0" index="0" speed="13.89" length="28.33" shape="501.60,-10.40 501.12,-4.60 499.99,3.66 498.65,11.89 497.53,17.61"/>
    </edge>
    <edge id=":K_14" function="internal">
        <lane id=":K_14_0" index="0" speed="8.96" length="3.48" shape="501.60,-10.40 501.17,-6.94"/>
    </edge>
    <edge id=":K_15" function="internal">
        <lane id=":K_15_0" index="0" speed="3.65" length="1.44" shape="501.60,-10.40 500.80,-9.20"/>
    </edge>
    <edge id=":K_31" function="internal">
        <lane id=":K_31_0" index="0" speed="8.96" length="14.58" shape="501.17,-6.94 500.95,-5.15 499.01,-1.40 495.76,0.85 491.22,1.60"/>
    </edge>
    <edge id=":K_32" function="internal">
        <lane id=":K_32_0" index="0" speed="3.65" length="3.23" shape="500.80,-9.20 500.00,-8.80 499.20,-9.20 498.40,-10.40"/>
    </edge>
    <edge id=":K_16" function="internal">
        <lane id=":K_16_0" index="0" speed="6.92" length="10.34" shape="491.22,-4.80 494.36,-5.15 496.61,-6.20 497.95,-7.95 498.40,-10.40"/>
    </edge>
    <edge id=":K_17" function="internal">
        <lane id=":K_17_0" index="0" speed="13.89" length="17.56" shape="491.22,-4.80 508.78,-4.80"/>
        <lane id=":K_17_1" index="1" speed="13.89" length="17.56" shape="491.22,-1.60 508.78,-1.60"/>
    </edge>
    <edge id=":K_19" function="internal">
        <lane id=":K_19_0" index="0" speed="11.51" length="3.02" shape="491.22,-1.60 494.15,-0.87"/>
    </edge>
    <edge id=":K_20" function="internal">
        <lane id=":K_20_0" index="0" speed="9.41" length="2.80" shape="491.22,-1.60 493.93,-0.87"/>
    </edge>
    <edge id=":K_21" function="internal">
        <lane id=":K_21_0" index="0" speed="3.65" length="1.44" shape="491.22,-1.60 492.42,-0.80"/>
    </edge>
    <edge id=":K_33" function="internal">
        <lane id=":K_33_0" index="0" speed="11.51" length="22.13" shape="494.15,-0.87 495.89,-0.44 499.84,3.02 503.07,8.80 505.58,16.89"/>
    </edge>
    <edge id=":K_34" function="internal">
        <lane id=":K_34_0" index="0" speed="9.41" length="20.75" shape="493.93,-0.87 495.66,-0.40 498.20,3.20 498.82,9.21 497.53,17.61"/>
    </edge>
    <edge id=":K_35" function="internal">
        <lane id=":K_35_0" index="0" speed="3.65" length="3.23" shape="492.42,-0.80 492.82,0.00 492.42,0.80 491.22,1.60"/>
    </edge>
    <edge id=":K_22" function="internal">
        <lane id=":K_22_0" index="0" speed="7.46" length="14.35" shape="494.42,16.89 495.27,11.60 495.03,7.82 493.68,5.56 491.22,4.80"/>
    </edge>
    <edge id=":K_23" function="internal">
        <lane id=":K_23_0" index="0" speed="13.89" length="27.60" shape="494.42,16.89 495.52,11.27 496.83,3.29 497.94,-4.71 498.40,-10.40"/>
    </edge>
    <edge id=":K_24" function="internal">
        <lane id=":K_24_0" index="0" speed="11.51" length="25.15" shape="494.42,16.89 496.93,8.80 500.16,3.02 504.11,-0.44 508.78,-1.60"/>
    </edge>
    <edge id=":K_25" function="internal">
        <lane id=":K_25_0" index="0" speed="6.25" length="15.28" shape="494.42,16.89 496.56,13.49 500.00,12.36 503.44,13.49 505.58,16.89"/>
    </edge>
    <edge id=":K_26" function="internal">
        <lane id=":K_26_0" index="0" speed="3.65" length="1.44" shape="494.42,16.89 495.47,15.90"/>
    </edge>
    <edge id=":K_36" function="internal">
        <lane id=":K_36_0" index="0" speed="3.65" length="3.23" shape="495.47,15.90 496.34,15.69 497.03,16.26 497.53,17.61"/>
    </edge>
    <edge id=":KNa_0" function="internal">
        <lane id=":KNa_0_0" index="0" speed="3.65" length="4.67" shape="431.56,300.36 430.51,301.35 429.64,301.56 428.95,300.99 428.44,299.64"/>
    </edge>
    <edge id=":KNb_0" function="internal">
        <lane id=":KNb_0_0" index="0" speed="3.65" length="4.67" shape="571.56,299.64 571.05,300.99 570.36,301.56 569.49,301.35 568.44,300.36"/>
    </edge>
    <edge id=":KS_0" function="internal">
        <lane id=":KS_0_0" index="0" speed="3.65" length="4.67" shape="498.40,-300.00 499.20,-301.20 500.00,-301.60 500.80,-301.20 501.60,-300.00"/>
    </edge>
    <edge id=":N_0" function="internal">
        <lane id=":N_0_0" index="0" speed="3.65" length="4.67" shape="1.60,300.00 0.80,301.20 0.00,301.60 -0.80,301.20 -1.60,300.00"/>
    </edge>
    <edge id=":S_0" function="internal">
        <lane id=":S_0_0" index="0" speed="3.65" length="4.67" shape="-1.60,-300.00 -0.80,-301.20 0.00,-301.60 0.80,-301.20 1.60,-300.00"/>
    </edge>
    <edge id=":S1_0" function="internal">
        <lane id=":S1_0_0" index="0" speed="13.89" length="8.42" shape="-195.60,4.59 -203.94,4.80"/>
        <lane id=":S1_0_1" index="1" speed="13.89" length="8.42" shape="-195.44,1.37 -203.94,1.60"/>
    </edge>
    <edge id=":S1_2" function="internal">
        <lane id=":S1_2_0" index="0" speed="7.68" length="27.59" shape="-195.44,1.37 -185.12,0.69 -181.66,0.00 -185.06,-0.68 -195.30,-1.37"/>
    </edge>
    <edge id=":S1_3" function="internal">
        <lane id=":S1_3_0" index="0" speed="13.89" length="8.72" shape="-203.94,-4.80 -195.14,-4.56"/>
        <lane id=":S1_3_1" index="1" speed="13.89" length="8.72" shape="-203.94,-1.60 -195.30,-1.37"/>
    </edge>
    <edge id=":S2_0" function="internal">
        <lane id=":S2_0_0" index="0" speed="13.89" length="8.72" shape="203.94,4.80 195.14,4.56"/>
        <lane id=":S2_0_1" index="1" speed="13.89" length="8.72" shape="203.94,1.60 195.30,1.37"/>
    </edge>
    <edge id=":S2_2" function="internal">
        <lane id=":S2_2_0" index="0" speed="13.89" length="8.42" shape="195.60,-4.59 203.94,-4.80"/>
        <lane id=":S2_2_1" index="1" speed="13.89" length="8.42" shape="195.44,-1.37 203.94,-1.60"/>
    </edge>
    <edge id=":S2_4" function="internal">
        <lane id=":S2_4_0" index="0" speed="7.68" length="27.59" shape="195.44,-1.37 185.12,-0.69 181.66,-0.00 185.06,0.68 195.30,1.37"/>
    </edge>
    <edge id=":W_0" function="internal">
        <lane id=":W_0_0" index="0" speed="3.65" length="4.67" shape="-500.00,1.60 -501.20,0.80 -501.60,0.00 -501.20,-0.80 -500.00,-1.60"/>
    </edge>

    <edge id="E_K" from="E" to="K" priority="-1">
        <lane id="E_K_0" index="0" speed="13.89" length="391.22" shape="900.00,4.80 508.78,4.80"/>
        <lane id="E_K_1" index="1" speed="13.89" length="391.22" shape="900.00,1.60 508.78,1.60"/>
    </edge>
    <edge id="J1_J2" from="J1" to="J2" priority="-1">
        <lane id="J1_J2_0" index="0" speed="13.89" length="0.20" shape="-1.60,0.10 -1.60,-0.10"/>
    </edge>
    <edge id="J1_N" from="J1" to="N" priority="-1">
        <lane id="J1_N_0" index="0" speed="13.89" length="286.16" shape="1.60,13.84 1.60,300.00"/>
    </edge>
    <edge id="J1_S2" from="J1" to="S2" priority="-1">
        <lane id="J1_S2_0" index="0" speed="13.89" length="188.40" shape="7.27,4.83 195.60,-4.59"/>
        <lane id="J1_S2_1" index="1" speed="13.89" length="188.40" shape="7.43,8.03 195.44,-1.37"/>
    </edge>
    <edge id="J2_J1" from="J2" to="J1" priority="-1">
        <lane id="J2_J1_0" index="0" speed="13.89" length="0.20" shape="1.60,-0.10 1.60,0.10"/>
    </edge>
    <edge id="J2_S" from="J2" to="S" priority="-1">
        <lane id="J2_S_0" index="0" speed="13.89" length="286.16" shape="-1.60,-13.84 -1.60,-300.00"/>
    </edge>
    <edge id="J2_S1" from="J2" to="S1" priority="-1">
        <lane id="J2_S1_0" index="0" speed="13.89" length="188.40" shape="-7.27,-4.83 -195.60,4.59"/>
        <lane id="J2_S1_1" index="1" speed="13.89" length="188.40" shape="-7.43,-8.03 -195.44,1.37"/>
    </edge>
    <edge id="KNa_K" from="KNa" to="K" priority="-1">
        <lane id="KNa_K_0" index="0" speed="13.89" length="290.34" shape="428.44,299.64 494.42,16.89"/>
    </edge>
    <edge id="KNb_K" from="KNb" to="K" priority="-1">
        <lane id="KNb_K_0" index="0" speed="13.89" length="290.34" shape="568.44,300.36 502.47,17.61"/>
    </edge>
    <edge id="KS_K" from="KS" to="K" priority="-1">
        <lane id="KS_K_0" index="0" speed="13.89" length="289.60" shape="501.60,-300.00 501.60,-10.40"/>
    </edge>
    <edge id="K_E" from="K" to="E" priority="-1">
        <lane id="K_E_0" index="0" speed="13.89" length="391.22" shape="508.78,-4.80 900.00,-4.80"/>
        <lane id="K_E_1" index="1" speed="13.89" length="391.22" shape="508.78,-1.60 900.00,-1.60"/>
    </edge>
    <edge id="K_KNa" from="K" to="KNa" priority="-1">
        <lane id="K_KNa_0" index="0" speed="13.89" length="290.34" shape="497.53,17.61 431.56,300.36"/>
    </edge>
    <edge id="K_KNb" from="K" to="KNb" priority="-1">
        <lane id="K_KNb_0" index="0" speed="13.89" length="290.34" shape="505.58,16.89 571.56,299.64"/>
    </edge>
    <edge id="K_KS" from="K" to="KS" priority="-1">
        <lane id="K_KS_0" index="0" speed="13.89" length="289.60" shape="498.40,-10.40 498.40,-300.00"/>
    </edge>
    <edge id="K_S2" from="K" to="S2" priority="-1">
        <lane id="K_S2_0" index="0" speed="13.89" length="287.28" shape="491.22,4.80 203.94,4.80"/>
        <lane id="K_S2_1" index="1" speed="13.89" length="287.28" shape="491.22,1.60 203.94,1.60"/>
    </edge>
    <edge id="N_J1" from="N" to="J1" priority="-1">
        <lane id="N_J1_0" index="0" speed="13.89" length="286.16" shape="-1.60,300.00 -1.60,13.84"/>
    </edge>
    <edge id="S1_J1" from="S1" to="J1" priority="-1">
        <lane id="S1_J1_0" index="0" speed="13.89" length="188.10" shape="-195.14,-4.56 -7.27,4.83"/>
        <lane id="S1_J1_1" index="1" speed="13.89" length="188.10" shape="-195.30,-1.37 -7.43,8.03"/>
    </edge>
    <edge id="S1_W" from="S1" to="W" priority="-1">
        <lane id="S1_W_0" index="0" speed="13.89" length="296.06" shape="-203.94,4.80 -500.00,4.80"/>
        <lane id="S1_W_1" index="1" speed="13.89" length="296.06" shape="-203.94,1.60 -500.00,1.60"/>
    </edge>
    <edge id="S2_J2" from="S2" to="J2" priority="-1">
        <lane id="S2_J2_0" index="0" speed="13.89" length="188.10" shape="195.14,4.56 7.27,-4.83"/>
        <lane id="S2_J2_1" index="1" speed="13.89" length="188.10" shape="195.30,1.37 7.43,-8.03"/>
    </edge>
    <edge id="S2_K" from="S2" to="K" priority="-1">
        <lane id="S2_K_0" index="0" speed="13.89" length="287.28" shape="203.94,-4.80 491.22,-4.80"/>
        <lane id="S2_K_1" index="1" speed="13.89" length="287.28" shape="203.94,-1.60 491.22,-1.60"/>
    </edge>
    <edge id="S_J2" from="S" to="J2" priority="-1">
        <lane id="S_J2_0" index="0" speed="13.89" length="286.16" shape="1.60,-300.00 1.60,-13.84"/>
    </edge>
    <edge id="W_S1" from="W" to="S1" priority="-1">
        <lane id="W_S1_0" index="0" speed="13.89" length="296.06" shape="-500.00,-4.80 -203.94,-4.80"/>
        <lane id="W_S1_1" index="1" speed="13.89" length="296.06" shape="-500.00,-1.60 -203.94,-1.60"/>
    </edge>

    <tlLogic id="K" type="static" programID="0" offset="0">
        <phase duration="24" state="rrrrrGGGGggrrrrrGGGgggrrrrr"/>
        <phase duration="3"  state="rrrrryyyyggrrrrryyygggrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrGGrrrrrrrrGGGrrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyrrrrrrrryyyrrrrr"/>
        <phase duration="24" state="ggGggrrrrrrGGgggrrrrrrrrrrr"/>
        <phase duration="3"  state="gyyyyrrrrrryyyyyrrrrrrrrrrr"/>
        <phase duration="24" state="GrrrrrrrrrrrrrrrrrrrrrGGGGg"/>
        <phase duration="3"  state="yrrrrrrrrrrrrrrrrrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="joinedS_J1_J2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrrrGGGGrrrGGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyyrrryyyyrrr"/>
        <phase duration="42" state="GggGGgrrrrGGgrrrrGgg"/>
        <phase duration="3"  state="yyyyyyrrrryyyrrrryyy"/>
    </tlLogic>

    <junction id="E" type="priority" x="900.00" y="0.00" incLanes="K_E_0 K_E_1" intLanes=":E_0_0" shape="900.00,0.00 900.00,-6.40 900.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="J1" type="traffic_light" x="0.00" y="10.00" incLanes="N_J1_0 J2_J1_0 S1_J1_0 S1_J1_1" intLanes=":J1_0_0 :J1_10_0 :J1_11_0 :J1_3_0 :J1_4_0 :J1_12_0 :J1_6_0 :J1_7_0 :J1_7_1 :J1_9_0" shape="-3.20,13.84 3.20,13.84 3.68,11.59 4.28,10.79 5.12,10.19 6.20,9.80 7.51,9.62 7.20,3.23 4.98,2.90 4.20,2.38 3.64,1.63 3.31,0.65 3.20,-0.57 -3.20,-0.57 -3.64,1.63 -4.20,2.38 -4.98,2.90 -5.97,3.18 -7.20,3.23 -7.51,9.62 -5.12,10.19 -4.28,10.79 -3.68,11.59 -3.32,12.61">
        <request index="0" response="1111000000" foes="1111100000" cont="0"/>
        <request index="1" response="1110010000" foes="1110010000" cont="1"/>
        <request index="2" response="1000010000" foes="1000010000" cont="1"/>
        <request index="3" response="0110000000" foes="0110000000" cont="0"/>
        <request index="4" response="1110000000" foes="1110000110" cont="0"/>
        <request index="5" response="0001000001" foes="0001000001" cont="1"/>
        <request index="6" response="0000000000" foes="0000100001" cont="0"/>
        <request index="7" response="0000000000" foes="0000011011" cont="0"/>
        <request index="8" response="0000000010" foes="0000011011" cont="0"/>
        <request index="9" response="0000000010" foes="0000010111" cont="0"/>
    </junction>
    <junction id="J2" type="traffic_light" x="0.00" y="-10.00" incLanes="J1_J2_0 S2_J2_0 S2_J2_1 S_J2_0" intLanes=":J2_0_0 :J2_1_0 :J2_10_0 :J2_3_0 :J2_4_0 :J2_4_1 :J2_6_0 :J2_7_0 :J2_11_0 :J2_12_0" shape="-3.20,0.57 3.20,0.57 3.64,-1.63 4.20,-2.38 4.98,-2.90 5.97,-3.18 7.20,-3.23 7.51,-9.62 5.12,-10.19 4.28,-10.79 3.68,-11.59 3.32,-12.61 3.20,-13.84 -3.20,-13.84 -3.68,-11.59 -4.28,-10.79 -5.12,-10.19 -6.20,-9.80 -7.51,-9.62 -7.20,-3.23 -4.98,-2.90 -4.20,-2.38 -3.64,-1.63 -3.31,-0.65">
        <request index="0" response="0000110000" foes="0000110000" cont="0"/>
        <request index="1" response="0001110000" foes="1101110000" cont="0"/>
        <request index="2" response="0010001000" foes="0010001000" cont="1"/>
        <request index="3" response="0000000000" foes="0010000100" cont="0"/>
        <request index="4" response="0000000000" foes="0110000011" cont="0"/>
        <request index="5" response="0100000000" foes="0110000011" cont="0"/>
        <request index="6" response="0100000000" foes="1110000010" cont="0"/>
        <request index="7" response="0001111000" foes="0001111100" cont="0"/>
        <request index="8" response="0001110010" foes="0001110010" cont="1"/>
        <request index="9" response="0001000010" foes="0001000010" cont="1"/>
    </junction>
    <junction id="K" type="traffic_light" x="500.00" y="0.00" incLanes="KNb_K_0 E_K_0 E_K_1 KS_K_0 S2_K_0 S2_K_1 KNa_K_0" intLanes=":K_0_0 :K_1_0 :K_2_0 :K_27_0 :K_28_0 :K_5_0 :K_6_0 :K_7_0 :K_7_1 :K_29_0 :K_30_0 :K_11_0 :K_12_0 :K_13_0 :K_31_0 :K_32_0 :K_16_0 :K_17_0 :K_17_1 :K_33_0 :K_34_0 :K_35_0 :K_22_0 :K_23_0 :K_24_0 :K_25_0 :K_36_0" shape="500.91,17.98 507.14,16.52 506.53,13.43 506.27,10.90 506.37,8.93 506.82,7.52 507.62,6.68 508.78,6.40 508.78,-6.40 505.68,-6.84 504.59,-7.40 503.82,-8.18 503.35,-9.18 503.20,-10.40 496.80,-10.40 496.18,-8.18 495.41,-7.40 494.32,-6.84 492.93,-6.51 491.22,-6.40 491.22,6.40 493.18,7.52 493.63,8.93 493.73,10.90 493.47,13.43 492.86,16.52 499.09,17.98">
        <request index="0"  response="000000100000010000001000000" foes="100000100000010000001000000" cont="0"/>
        <request index="1"  response="011110100000010000111000000" foes="011110100000010000111000000" cont="0"/>
        <request index="2"  response="000100011110000001111000000" foes="011100011111110001111000000" cont="0"/>
        <request index="3"  response="011000111100001001111000000" foes="011000111100001011111000000" cont="1"/>
        <request index="4"  response="010000010000001000000100000" foes="010000010000001000000100000" cont="1"/>
        <request index="5"  response="000000000000000000000000000" foes="010000010000001000000010000" cont="0"/>
        <request index="6"  response="000000000000000000000001000" foes="110000110000011000000001111" cont="0"/>
        <request index="7"  response="000000000000000000000001000" foes="001111110000111000000001110" cont="0"/>
        <request index="8"  response="000000000000100000000001000" foes="001111110000111000000001110" cont="0"/>
        <request index="9"  response="000000001110100000000001000" foes="001100001111111000000001100" cont="1"/>
        <request index="10" response="001000001100000000000001000" foes="001000001100000000000001000" cont="1"/>
        <request index="11" response="000000001100000000000000000" foes="000000001100000000000000000" cont="0"/>
        <request index="12" response="000000011100000001111100000" foes="011000011100000001111111000" cont="0"/>
        <request index="13" response="000000111100000001111000100" foes="111000111100000001111000111" cont="0"/>
        <request index="14" response="000100111100000001110000100" foes="000101111100000001110000100" cont="1"/>
        <request index="15" response="000100000010000001000000100" foes="000100000010000001000000100" cont="1"/>
        <request index="16" response="000000000000000000000000000" foes="000100000001000001000000100" cont="0"/>
        <request index="17" response="000000000000100000000000000" foes="001100000000111111000001100" cont="0"/>
        <request index="18" response="000000000000100000000001000" foes="001100000000111111000001100" cont="0"/>
        <request index="19" response="000000000000100000111101000" foes="011100000000111000111111100" cont="1"/>
        <request index="20" response="000000000000100000111000000" foes="111100000000110000111001011" cont="1"/>
        <request index="21" response="000000000000100000110000000" foes="000000000000100000110000000" cont="1"/>
        <request index="22" response="000000000000000000110000000" foes="000000000000000000110000010" cont="0"/>
        <request index="23" response="000000111110100001110000000" foes="000000111111100001110000110" cont="0"/>
        <request index="24" response="000000111100011001110001100" foes="000000111100011011110001110" cont="0"/>
        <request index="25" response="000000110000011000001101100" foes="000000110000011000001111110" cont="0"/>
        <request index="26" response="000000100000010000001000001" foes="000000100000010000001000001" cont="1"/>
    </junction>
    <junction id="KNa" type="priority" x="430.00" y="300.00" incLanes="K_KNa_0" intLanes=":KNa_0_0" shape="430.00,300.00 433.12,300.73 430.00,300.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="KNb" type="priority" x="570.00" y="300.00" incLanes="K_KNb_0" intLanes=":KNb_0_0" shape="570.00,300.00 573.12,299.27 570.00,300.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="KS" type="priority" x="500.00" y="-300.00" incLanes="K_KS_0" intLanes=":KS_0_0" shape="500.00,-300.00 496.80,-300.00 500.00,-300.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="N" type="priority" x="0.00" y="300.00" incLanes="J1_N_0" intLanes=":N_0_0" shape="0.00,300.00 3.20,300.00 0.00,300.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S" type="priority" x="0.00" y="-300.00" incLanes="J2_S_0" intLanes=":S_0_0" shape="0.00,-300.00 -3.20,-300.00 0.00,-300.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S1" type="priority" x="-200.00" y="0.00" incLanes="J2_S1_0 J2_S1_1 W_S1_0 W_S1_1" intLanes=":S1_0_0 :S1_0_1 :S1_2_0 :S1_3_0 :S1_3_1" shape="-195.68,6.19 -195.06,-6.16 -203.99,-6.40 -203.99,6.40">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="11000" foes="11000" cont="0"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00000" foes="00100" cont="0"/>
    </junction>
    <junction id="S2" type="priority" x="200.00" y="0.00" incLanes="K_S2_0 K_S2_1 J1_S2_0 J1_S2_1" intLanes=":S2_0_0 :S2_0_1 :S2_2_0 :S2_2_1 :S2_4_0" shape="203.99,6.40 203.99,-6.40 195.68,-6.19 195.06,6.16">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00011" foes="00011" cont="0"/>
    </junction>
    <junction id="W" type="priority" x="-500.00" y="0.00" incLanes="S1_W_0 S1_W_1" intLanes=":W_0_0" shape="-500.00,0.00 -500.00,6.40 -500.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":J1_10_0" type="internal" x="-1.04" y="11.47" incLanes=":J1_1_0 J2_J1_0" intLanes=":J1_3_0 :J1_4_0 :J1_7_0 :J1_7_1 :J1_9_0"/>
    <junction id=":J1_11_0" type="internal" x="-0.80" y="12.64" incLanes=":J1_2_0 J2_J1_0 S1_J1_1" intLanes=":J1_4_0 :J1_9_0"/>
    <junction id=":J1_12_0" type="internal" x="0.80" y="1.30" incLanes=":J1_5_0 N_J1_0 S1_J1_0" intLanes=":J1_0_0 :J1_6_0"/>
    <junction id=":J2_10_0" type="internal" x="-0.80" y="-1.30" incLanes=":J2_2_0 S2_J2_0 S_J2_0" intLanes=":J2_3_0 :J2_7_0"/>
    <junction id=":J2_11_0" type="internal" x="1.04" y="-11.47" incLanes=":J2_8_0 J1_J2_0" intLanes=":J2_0_0 :J2_1_0 :J2_4_0 :J2_4_1 :J2_6_0"/>
    <junction id=":J2_12_0" type="internal" x="0.80" y="-12.64" incLanes=":J2_9_0 J1_J2_0 S2_J2_1" intLanes=":J2_1_0 :J2_6_0"/>
    <junction id=":K_27_0" type="internal" x="501.33" y="7.73" incLanes=":K_3_0 KS_K_0" intLanes=":K_6_0 :K_7_0 :K_7_1 :K_9_0 :K_10_0 :K_11_0 :K_12_0 :K_17_0 :K_17_1 :K_19_0 :K_24_0 :K_25_0"/>
    <junction id=":K_28_0" type="internal" x="502.97" y="16.26" incLanes=":K_4_0 E_K_0 KNa_K_0 KS_K_0 S2_K_1" intLanes=":K_5_0 :K_12_0 :K_19_0 :K_25_0"/>
    <junction id=":K_29_0" type="internal" x="504.47" y="0.89" incLanes=":K_9_0 S2_K_0 S2_K_1" intLanes=":K_2_0 :K_3_0 :K_12_0 :K_13_0 :K_14_0 :K_15_0 :K_16_0 :K_17_0 :K_17_1 :K_23_0 :K_24_0"/>
    <junction id=":K_30_0" type="internal" x="507.58" y="0.80" incLanes=":K_10_0 KNa_K_0 KNb_K_0 KS_K_0 S2_K_0 S2_K_1" intLanes=":K_3_0 :K_11_0 :K_17_0 :K_17_1 :K_24_0"/>
    <junction id=":K_31_0" type="internal" x="501.17" y="-6.94" incLanes=":K_14_0 KNb_K_0" intLanes=":K_1_0 :K_2_0 :K_7_0 :K_7_1 :K_9_0 :K_17_0 :K_17_1 :K_19_0 :K_20_0 :K_21_0 :K_22_0 :K_23_0"/>
    <junction id=":K_32_0" type="internal" x="500.80" y="-9.20" incLanes=":K_15_0 E_K_1 KNa_K_0 KNb_K_0 S2_K_0" intLanes=":K_2_0 :K_9_0 :K_16_0 :K_23_0"/>
    <junction id=":K_33_0" type="internal" x="494.15" y="-0.87" incLanes=":K_19_0 E_K_0 E_K_1" intLanes=":K_2_0 :K_3_0 :K_4_0 :K_5_0 :K_6_0 :K_7_0 :K_7_1 :K_12_0 :K_13_0 :K_14_0 :K_23_0 :K_24_0 :K_25_0"/>
    <junction id=":K_34_0" type="internal" x="493.93" y="-0.87" incLanes=":K_20_0 E_K_0 E_K_1" intLanes=":K_0_0 :K_1_0 :K_6_0 :K_7_0 :K_7_1 :K_13_0 :K_14_0 :K_23_0 :K_24_0 :K_25_0 :K_26_0"/>
    <junction id=":K_35_0" type="internal" x="492.42" y="-0.80" incLanes=":K_21_0 E_K_0 E_K_1 KNa_K_0 KNb_K_0 KS_K_0" intLanes=":K_1_0 :K_7_0 :K_7_1 :K_14_0 :K_22_0"/>
    <junction id=":K_36_0" type="internal" x="495.47" y="15.90" incLanes=":K_26_0 E_K_0 KNb_K_0 KS_K_0 S2_K_1" intLanes=":K_0_0 :K_6_0 :K_13_0 :K_20_0"/>

    <connection from="E_K" to="K_KNb" fromLane="0" toLane="0" via=":K_5_0" tl="K" linkIndex="5" dir="r" state="O"/>
    <connection from="E_K" to="K_KNa" fromLane="0" toLane="0" via=":K_6_0" tl="K" linkIndex="6" dir="R" state="O"/>
    <connection from="E_K" to="K_S2" fromLane="0" toLane="0" via=":K_7_0" tl="K" linkIndex="7" dir="s" state="O"/>
    <connection from="E_K" to="K_S2" fromLane="1" toLane="1" via=":K_7_1" tl="K" linkIndex="8" dir="s" state="O"/>
    <connection from="E_K" to="K_KS" fromLane="1" toLane="0" via=":K_9_0" tl="K" linkIndex="9" dir="l" state="o"/>
    <connection from="E_K" to="K_E" fromLane="1" toLane="1" via=":K_10_0" tl="K" linkIndex="10" dir="t" state="o"/>
    <connection from="J1_J2" to="J2_S1" fromLane="0" toLane="0" via=":J2_0_0" tl="joinedS_J1_J2" linkIndex="10" dir="r" state="o"/>
    <connection from="J1_J2" to="J2_S" fromLane="0" toLane="0" via=":J2_1_0" tl="joinedS_J1_J2" linkIndex="11" dir="s" state="o"/>
    <connection from="J1_J2" to="J2_J1" fromLane="0" toLane="0" via=":J2_2_0" tl="joinedS_J1_J2" linkIndex="12" dir="t" state="o"/>
    <connection from="J1_N" to="N_J1" fromLane="0" toLane="0" via=":N_0_0" dir="t" state="M"/>
    <connection from="J1_S2" to="S2_K" fromLane="0" toLane="0" keepClear="0" via=":S2_2_0" dir="s" state="M"/>
    <connection from="J1_S2" to="S2_K" fromLane="1" toLane="1" keepClear="0" via=":S2_2_1" dir="s" state="M"/>
    <connection from="J1_S2" to="S2_J2" fromLane="1" toLane="1" via=":S2_4_0" dir="r" state="m"/>
    <connection from="J2_J1" to="J1_S2" fromLane="0" toLane="0" via=":J1_3_0" tl="joinedS_J1_J2" linkIndex="3" dir="r" state="o"/>
    <connection from="J2_J1" to="J1_N" fromLane="0" toLane="0" via=":J1_4_0" tl="joinedS_J1_J2" linkIndex="4" dir="s" state="o"/>
    <connection from="J2_J1" to="J1_J2" fromLane="0" toLane="0" via=":J1_5_0" tl="joinedS_J1_J2" linkIndex="5" dir="t" state="o"/>
    <connection from="J2_S" to="S_J2" fromLane="0" toLane="0" via=":S_0_0" dir="t" state="M"/>
    <connection from="J2_S1" to="S1_W" fromLane="0" toLane="0" via=":S1_0_0" dir="s" state="M"/>
    <connection from="J2_S1" to="S1_W" fromLane="1" toLane="1" via=":S1_0_1" dir="s" state="M"/>
    <connection from="J2_S1" to="S1_J1" fromLane="1" toLane="1" via=":S1_2_0" dir="r" state="m"/>
    <connection from="KNa_K" to="K_S2" fromLane="0" toLane="0" via=":K_22_0" tl="K" linkIndex="22" dir="r" state="o"/>
    <connection from="KNa_K" to="K_KS" fromLane="0" toLane="0" via=":K_23_0" tl="K" linkIndex="23" dir="s" state="o"/>
    <connection from="KNa_K" to="K_E" fromLane="0" toLane="1" via=":K_24_0" tl="K" linkIndex="24" dir="L" state="o"/>
    <connection from="KNa_K" to="K_KNb" fromLane="0" toLane="0" via=":K_25_0" tl="K" linkIndex="25" dir="l" state="o"/>
    <connection from="KNa_K" to="K_KNa" fromLane="0" toLane="0" via=":K_26_0" tl="K" linkIndex="26" dir="t" state="o"/>
    <connection from="KNb_K" to="K_KNa" fromLane="0" toLane="0" via=":K_0_0" tl="K" linkIndex="0" dir="r" state="o"/>
    <connection from="KNb_K" to="K_S2" fromLane="0" toLane="0" via=":K_1_0" tl="K" linkIndex="1" dir="R" state="o"/>
    <connection from="KNb_K" to="K_KS" fromLane="0" toLane="0" via=":K_2_0" tl="K" linkIndex="2" dir="s" state="o"/>
    <connection from="KNb_K" to="K_E" fromLane="0" toLane="1" via=":K_3_0" tl="K" linkIndex="3" dir="l" state="o"/>
    <connection from="KNb_K" to="K_KNb" fromLane="0" toLane="0" via=":K_4_0" tl="K" linkIndex="4" dir="t" state="o"/>
    <connection from="KS_K" to="K_E" fromLane="0" toLane="0" via=":K_11_0" tl="K" linkIndex="11" dir="r" state="o"/>
    <connection from="KS_K" to="K_KNb" fromLane="0" toLane="0" via=":K_12_0" tl="K" linkIndex="12" dir="R" state="o"/>
    <connection from="KS_K" to="K_KNa" fromLane="0" toLane="0" via=":K_13_0" tl="K" linkIndex="13" dir="s" state="o"/>
    <connection from="KS_K" to="K_S2" fromLane="0" toLane="1" via=":K_14_0" tl="K" linkIndex="14" dir="l" state="o"/>
    <connection from="KS_K" to="K_KS" fromLane="0" toLane="0" via=":K_15_0" tl="K" linkIndex="15" dir="t" state="o"/>
    <connection from="K_E" to="E_K" fromLane="1" toLane="1" via=":E_0_0" dir="t" state="M"/>
    <connection from="K_KNa" to="KNa_K" fromLane="0" toLane="0" via=":KNa_0_0" dir="t" state="M"/>
    <connection from="K_KNb" to="KNb_K" fromLane="0" toLane="0" via=":KNb_0_0" dir="t" state="M"/>
    <connection from="K_KS" to="KS_K" fromLane="0" toLane="0" via=":KS_0_0" dir="t" state="M"/>
    <connection from="K_S2" to="S2_J2" fromLane="0" toLane="0" keepClear="0" via=":S2_0_0" dir="s" state="M"/>
    <connection from="K_S2" to="S2_J2" fromLane="1" toLane="1" keepClear="0" via=":S2_0_1" dir="s" state="M"/>
    <connection from="N_J1" to="J1_J2" fromLane="0" toLane="0" via=":J1_0_0" tl="joinedS_J1_J2" linkIndex="0" dir="s" state="o"/>
    <connection from="N_J1" to="J1_S2" fromLane="0" toLane="1" via=":J1_1_0" tl="joinedS_J1_J2" linkIndex="1" dir="l" state="o"/>
    <connection from="N_J1" to="J1_N" fromLane="0" toLane="0" via=":J1_2_0" tl="joinedS_J1_J2" linkIndex="2" dir="t" state="o"/>
    <connection from="S1_J1" to="J1_J2" fromLane="0" toLane="0" via=":J1_6_0" tl="joinedS_J1_J2" linkIndex="6" dir="r" state="O"/>
    <connection from="S1_J1" to="J1_S2" fromLane="0" toLane="0" via=":J1_7_0" tl="joinedS_J1_J2" linkIndex="7" dir="s" state="O"/>
    <connection from="S1_J1" to="J1_S2" fromLane="1" toLane="1" via=":J1_7_1" tl="joinedS_J1_J2" linkIndex="8" dir="s" state="O"/>
    <connection from="S1_J1" to="J1_N" fromLane="1" toLane="0" via=":J1_9_0" tl="joinedS_J1_J2" linkIndex="9" dir="l" state="O"/>
    <connection from="S1_W" to="W_S1" fromLane="1" toLane="1" via=":W_0_0" dir="t" state="M"/>
    <connection from="S2_J2" to="J2_J1" fromLane="0" toLane="0" via=":J2_3_0" tl="joinedS_J1_J2" linkIndex="13" dir="r" state="O"/>
    <connection from="S2_J2" to="J2_S1" fromLane="0" toLane="0" via=":J2_4_0" tl="joinedS_J1_J2" linkIndex="14" dir="s" state="O"/>
    <connection from="S2_J2" to="J2_S1" fromLane="1" toLane="1" via=":J2_4_1" tl="joinedS_J1_J2" linkIndex="15" dir="s" state="O"/>
    <connection from="S2_J2" to="J2_S" fromLane="1" toLane="0" via=":J2_6_0" tl="joinedS_J1_J2" linkIndex="16" dir="l" state="O"/>
    <connection from="S2_K" to="K_KS" fromLane="0" toLane="0" via=":K_16_0" tl="K" linkIndex="16" dir="r" state="O"/>
    <connection from="S2_K" to="K_E" fromLane="0" toLane="0" via=":K_17_0" tl="K" linkIndex="17" dir="s" state="O"/>
    <connection from="S2_K" to="K_E" fromLane="1" toLane="1" via=":K_17_1" tl="K" linkIndex="18" dir="s" state="O"/>
    <connection from="S2_K" to="K_KNb" fromLane="1" toLane="0" via=":K_19_0" tl="K" linkIndex="19" dir="L" state="o"/>
    <connection from="S2_K" to="K_KNa" fromLane="1" toLane="0" via=":K_20_0" tl="K" linkIndex="20" dir="l" state="o"/>
    <connection from="S2_K" to="K_S2" fromLane="1" toLane="1" via=":K_21_0" tl="K" linkIndex="21" dir="t" state="o"/>
    <connection from="S_J2" to="J2_J1" fromLane="0" toLane="0" via=":J2_7_0" tl="joinedS_J1_J2" linkIndex="17" dir="s" state="o"/>
    <connection from="S_J2" to="J2_S1" fromLane="0" toLane="1" via=":J2_8_0" tl="joinedS_J1_J2" linkIndex="18" dir="l" state="o"/>
    <connection from="S_J2" to="J2_S" fromLane="0" toLane="0" via=":J2_9_0" tl="joinedS_J1_J2" linkIndex="19" dir="t" state="o"/>
    <connection from="W_S1" to="S1_J1" fromLane="0" toLane="0" via=":S1_3_0" dir="s" state="M"/>
    <connection from="W_S1" to="S1_J1" fromLane="1" toLane="1" via=":S1_3_1" dir="s" state="M"/>

    <connection from=":E_0" to="E_K" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J1_0" to="J1_J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1" to="J1_S2" fromLane="0" toLane="1" via=":J1_10_0" dir="l" state="m"/>
    <connection from=":J1_10" to="J1_S2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_2" to="J1_N" fromLane="0" toLane="0" via=":J1_11_0" dir="t" state="m"/>
    <connection from=":J1_11" to="J1_N" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":J1_3" to="J1_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_4" to="J1_N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_5" to="J1_J2" fromLane="0" toLane="0" via=":J1_12_0" dir="t" state="m"/>
    <connection from=":J1_12" to="J1_J2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":J1_6" to="J1_J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_7" to="J1_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_7" to="J1_S2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_9" to="J1_N" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_0" to="J2_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_1" to="J2_S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2" to="J2_J1" fromLane="0" toLane="0" via=":J2_10_0" dir="t" state="m"/>
    <connection from=":J2_10" to="J2_J1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":J2_3" to="J2_J1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_4" to="J2_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4" to="J2_S1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_6" to="J2_S" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_7" to="J2_J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_8" to="J2_S1" fromLane="0" toLane="1" via=":J2_11_0" dir="l" state="m"/>
    <connection from=":J2_11" to="J2_S1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_9" to="J2_S" fromLane="0" toLane="0" via=":J2_12_0" dir="t" state="m"/>
    <connection from=":J2_12" to="J2_S" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":K_0" to="K_KNa" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":K_1" to="K_S2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":K_2" to="K_KS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":K_3" to="K_E" fromLane="0" toLane="1" via=":K_27_0" dir="l" state="m"/>
    <connection from=":K_27" to="K_E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":K_4" to="K_KNb" fromLane="0" toLane="0" via=":K_28_0" dir="t" state="m"/>
    <connection from=":K_28" to="K_KNb" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":K_5" to="K_KNb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":K_6" to="K_KNa" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":K_7" to="K_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":K_7" to="K_S2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":K_9" to="K_KS" fromLane="0" toLane="0" via=":K_29_0" dir="l" state="m"/>
    <connection from=":K_29" to="K_KS" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":K_10" to="K_E" fromLane="0" toLane="1" via=":K_30_0" dir="t" state="m"/>
    <connection from=":K_30" to="K_E" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":K_11" to="K_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":K_12" to="K_KNb" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":K_13" to="K_KNa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":K_14" to="K_S2" fromLane="0" toLane="1" via=":K_31_0" dir="l" state="m"/>
    <connection from=":K_31" to="K_S2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":K_15" to="K_KS" fromLane="0" toLane="0" via=":K_32_0" dir="t" state="m"/>
    <connection from=":K_32" to="K_KS" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":K_16" to="K_KS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":K_17" to="K_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":K_17" to="K_E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":K_19" to="K_KNb" fromLane="0" toLane="0" via=":K_33_0" dir="L" state="m"/>
    <connection from=":K_33" to="K_KNb" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":K_20" to="K_KNa" fromLane="0" toLane="0" via=":K_34_0" dir="l" state="m"/>
    <connection from=":K_34" to="K_KNa" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":K_21" to="K_S2" fromLane="0" toLane="1" via=":K_35_0" dir="t" state="m"/>
    <connection from=":K_35" to="K_S2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":K_22" to="K_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":K_23" to="K_KS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":K_24" to="K_E" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":K_25" to="K_KNb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":K_26" to="K_KNa" fromLane="0" toLane="0" via=":K_36_0" dir="t" state="m"/>
    <connection from=":K_36" to="K_KNa" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":KNa_0" to="KNa_K" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":KNb_0" to="KNb_K" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":KS_0" to="KS_K" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":N_0" to="N_J1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":S_0" to="S_J2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":S1_0" to="S1_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S1_0" to="S1_W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":S1_2" to="S1_J1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":S1_3" to="S1_J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S1_3" to="S1_J1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":S2_0" to="S2_J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S2_0" to="S2_J2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":S2_2" to="S2_K" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S2_2" to="S2_K" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":S2_4" to="S2_J2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":W_0" to="W_S1" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
