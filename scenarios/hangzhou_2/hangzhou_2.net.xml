<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T07:06:05.838080+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmp9ob9qr3g/hangzhou_2.nod.xml"/>
        <edge-files value="/tmp/tmp9ob9qr3g/hangzhou_2.edg.xml"/>
        <connection-files value="/tmp/tmp9ob9qr3g/hangzhou_2.con.xml"/>
    </input>

    <output>
        <precision value="3"/>
        <output-file value="/work/main/scenarios/hangzhou_2/hangzhou_2.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.lanewidth value="4"/>
    </building_defaults>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.500" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.000,0.000" convBoundary="0.000,0.000,4000.000,3000.000" origBoundary="0.000,0.000,4000.000,3000.000" projParameter="!"/>

    <edge id=":intersection_1_1_0" function="internal">
        <lane id=":intersection_1_1_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="790.000,616.000 789.625,613.375 788.500,611.500 786.625,610.375 784.000,610.000"/>
    </edge>
    <edge id=":intersection_1_1_1" function="internal">
        <lane id=":intersection_1_1_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="794.000,616.000 794.000,584.000"/>
    </edge>
    <edge id=":intersection_1_1_2" function="internal">
        <lane id=":intersection_1_1_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="798.000,616.000 799.125,608.125 802.500,602.500 802.839,602.296"/>
    </edge>
    <edge id=":intersection_1_1_12" function="internal">
        <lane id=":intersection_1_1_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="802.839,602.296 808.125,599.125 816.000,598.000"/>
    </edge>
    <edge id=":intersection_1_1_3" function="internal">
        <lane id=":intersection_1_1_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="816.000,610.000 813.375,610.375 811.500,611.500 810.375,613.375 810.000,616.000"/>
    </edge>
    <edge id=":intersection_1_1_4" function="internal">
        <lane id=":intersection_1_1_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="816.000,606.000 784.000,606.000"/>
    </edge>
    <edge id=":intersection_1_1_5" function="internal">
        <lane id=":intersection_1_1_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="816.000,602.000 808.125,600.875 802.500,597.500 802.296,597.161"/>
    </edge>
    <edge id=":intersection_1_1_13" function="internal">
        <lane id=":intersection_1_1_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="802.296,597.161 799.125,591.875 798.000,584.000"/>
    </edge>
    <edge id=":intersection_1_1_6" function="internal">
        <lane id=":intersection_1_1_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="810.000,584.000 810.375,586.625 811.500,588.500 813.375,589.625 816.000,590.000"/>
    </edge>
    <edge id=":intersection_1_1_7" function="internal">
        <lane id=":intersection_1_1_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="806.000,584.000 806.000,616.000"/>
    </edge>
    <edge id=":intersection_1_1_8" function="internal">
        <lane id=":intersection_1_1_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="802.000,584.000 800.875,591.875 797.500,597.500 797.161,597.704"/>
    </edge>
    <edge id=":intersection_1_1_14" function="internal">
        <lane id=":intersection_1_1_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="797.161,597.704 791.875,600.875 784.000,602.000"/>
    </edge>
    <edge id=":intersection_1_1_9" function="internal">
        <lane id=":intersection_1_1_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="784.000,590.000 786.625,589.625 788.500,588.500 789.625,586.625 790.000,584.000"/>
    </edge>
    <edge id=":intersection_1_1_10" function="internal">
        <lane id=":intersection_1_1_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="784.000,594.000 816.000,594.000"/>
    </edge>
    <edge id=":intersection_1_1_11" function="internal">
        <lane id=":intersection_1_1_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="784.000,598.000 791.875,599.125 797.500,602.500 797.704,602.839"/>
    </edge>
    <edge id=":intersection_1_1_15" function="internal">
        <lane id=":intersection_1_1_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="797.704,602.839 800.875,608.125 802.000,616.000"/>
    </edge>
    <edge id=":intersection_1_2_0" function="internal">
        <lane id=":intersection_1_2_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="790.000,1216.000 789.625,1213.375 788.500,1211.500 786.625,1210.375 784.000,1210.000"/>
    </edge>
    <edge id=":intersection_1_2_1" function="internal">
        <lane id=":intersection_1_2_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="794.000,1216.000 794.000,1184.000"/>
    </edge>
    <edge id=":intersection_1_2_2" function="internal">
        <lane id=":intersection_1_2_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="798.000,1216.000 799.125,1208.125 802.500,1202.500 802.839,1202.296"/>
    </edge>
    <edge id=":intersection_1_2_12" function="internal">
        <lane id=":intersection_1_2_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="802.839,1202.296 808.125,1199.125 816.000,1198.000"/>
    </edge>
    <edge id=":intersection_1_2_3" function="internal">
        <lane id=":intersection_1_2_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="816.000,1210.000 813.375,1210.375 811.500,1211.500 810.375,1213.375 810.000,1216.000"/>
    </edge>
    <edge id=":intersection_1_2_4" function="internal">
        <lane id=":intersection_1_2_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="816.000,1206.000 784.000,1206.000"/>
    </edge>
    <edge id=":intersection_1_2_5" function="internal">
        <lane id=":intersection_1_2_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="816.000,1202.000 808.125,1200.875 802.500,1197.500 802.296,1197.161"/>
    </edge>
    <edge id=":intersection_1_2_13" function="internal">
        <lane id=":intersection_1_2_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="802.296,1197.161 799.125,1191.875 798.000,1184.000"/>
    </edge>
    <edge id=":intersection_1_2_6" function="internal">
        <lane id=":intersection_1_2_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="810.000,1184.000 810.375,1186.625 811.500,1188.500 813.375,1189.625 816.000,1190.000"/>
    </edge>
    <edge id=":intersection_1_2_7" function="internal">
        <lane id=":intersection_1_2_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="806.000,1184.000 806.000,1216.000"/>
    </edge>
    <edge id=":intersection_1_2_8" function="internal">
        <lane id=":intersection_1_2_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="802.000,1184.000 800.875,1191.875 797.500,1197.500 797.161,1197.704"/>
    </edge>
    <edge id=":intersection_1_2_14" function="internal">
        <lane id=":intersection_1_2_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="797.161,1197.704 791.875,1200.875 784.000,1202.000"/>
    </edge>
    <edge id=":intersection_1_2_9" function="internal">
        <lane id=":intersection_1_2_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="784.000,1190.000 786.625,1189.625 788.500,1188.500 789.625,1186.625 790.000,1184.000"/>
    </edge>
    <edge id=":intersection_1_2_10" function="internal">
        <lane id=":intersection_1_2_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="784.000,1194.000 816.000,1194.000"/>
    </edge>
    <edge id=":intersection_1_2_11" function="internal">
        <lane id=":intersection_1_2_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="784.000,1198.000 791.875,1199.125 797.500,1202.500 797.704,1202.839"/>
    </edge>
    <edge id=":intersection_1_2_15" function="internal">
        <lane id=":intersection_1_2_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="797.704,1202.839 800.875,1208.125 802.000,1216.000"/>
    </edge>
    <edge id=":intersection_1_3_0" function="internal">
        <lane id=":intersection_1_3_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="790.000,1816.000 789.625,1813.375 788.500,1811.500 786.625,1810.375 784.000,1810.000"/>
    </edge>
    <edge id=":intersection_1_3_1" function="internal">
        <lane id=":intersection_1_3_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="794.000,1816.000 794.000,1784.000"/>
    </edge>
    <edge id=":intersection_1_3_2" function="internal">
        <lane id=":intersection_1_3_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="798.000,1816.000 799.125,1808.125 802.500,1802.500 802.839,1802.296"/>
    </edge>
    <edge id=":intersection_1_3_12" function="internal">
        <lane id=":intersection_1_3_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="802.839,1802.296 808.125,1799.125 816.000,1798.000"/>
    </edge>
    <edge id=":intersection_1_3_3" function="internal">
        <lane id=":intersection_1_3_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="816.000,1810.000 813.375,1810.375 811.500,1811.500 810.375,1813.375 810.000,1816.000"/>
    </edge>
    <edge id=":intersection_1_3_4" function="internal">
        <lane id=":intersection_1_3_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="816.000,1806.000 784.000,1806.000"/>
    </edge>
    <edge id=":intersection_1_3_5" function="internal">
        <lane id=":intersection_1_3_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="816.000,1802.000 808.125,1800.875 802.500,1797.500 802.296,1797.161"/>
    </edge>
    <edge id=":intersection_1_3_13" function="internal">
        <lane id=":intersection_1_3_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="802.296,1797.161 799.125,1791.875 798.000,1784.000"/>
    </edge>
    <edge id=":intersection_1_3_6" function="internal">
        <lane id=":intersection_1_3_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="810.000,1784.000 810.375,1786.625 811.500,1788.500 813.375,1789.625 816.000,1790.000"/>
    </edge>
    <edge id=":intersection_1_3_7" function="internal">
        <lane id=":intersection_1_3_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="806.000,1784.000 806.000,1816.000"/>
    </edge>
    <edge id=":intersection_1_3_8" function="internal">
        <lane id=":intersection_1_3_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="802.000,1784.000 800.875,1791.875 797.500,1797.500 797.161,1797.704"/>
    </edge>
    <edge id=":intersection_1_3_14" function="internal">
        <lane id=":intersection_1_3_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="797.161,1797.704 791.875,1800.875 784.000,1802.000"/>
    </edge>
    <edge id=":intersection_1_3_9" function="internal">
        <lane id=":intersection_1_3_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="784.000,1790.000 786.625,1789.625 788.500,1788.500 789.625,1786.625 790.000,1784.000"/>
    </edge>
    <edge id=":intersection_1_3_10" function="internal">
        <lane id=":intersection_1_3_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="784.000,1794.000 816.000,1794.000"/>
    </edge>
    <edge id=":intersection_1_3_11" function="internal">
        <lane id=":intersection_1_3_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="784.000,1798.000 791.875,1799.125 797.500,1802.500 797.704,1802.839"/>
    </edge>
    <edge id=":intersection_1_3_15" function="internal">
        <lane id=":intersection_1_3_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="797.704,1802.839 800.875,1808.125 802.000,1816.000"/>
    </edge>
    <edge id=":intersection_1_4_0" function="internal">
        <lane id=":intersection_1_4_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="790.000,2416.000 789.625,2413.375 788.500,2411.500 786.625,2410.375 784.000,2410.000"/>
    </edge>
    <edge id=":intersection_1_4_1" function="internal">
        <lane id=":intersection_1_4_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="794.000,2416.000 794.000,2384.000"/>
    </edge>
    <edge id=":intersection_1_4_2" function="internal">
        <lane id=":intersection_1_4_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="798.000,2416.000 799.125,2408.125 802.500,2402.500 802.839,2402.296"/>
    </edge>
    <edge id=":intersection_1_4_12" function="internal">
        <lane id=":intersection_1_4_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="802.839,2402.296 808.125,2399.125 816.000,2398.000"/>
    </edge>
    <edge id=":intersection_1_4_3" function="internal">
        <lane id=":intersection_1_4_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="816.000,2410.000 813.375,2410.375 811.500,2411.500 810.375,2413.375 810.000,2416.000"/>
    </edge>
    <edge id=":intersection_1_4_4" function="internal">
        <lane id=":intersection_1_4_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="816.000,2406.000 784.000,2406.000"/>
    </edge>
    <edge id=":intersection_1_4_5" function="internal">
        <lane id=":intersection_1_4_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="816.000,2402.000 808.125,2400.875 802.500,2397.500 802.296,2397.161"/>
    </edge>
    <edge id=":intersection_1_4_13" function="internal">
        <lane id=":intersection_1_4_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="802.296,2397.161 799.125,2391.875 798.000,2384.000"/>
    </edge>
    <edge id=":intersection_1_4_6" function="internal">
        <lane id=":intersection_1_4_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="810.000,2384.000 810.375,2386.625 811.500,2388.500 813.375,2389.625 816.000,2390.000"/>
    </edge>
    <edge id=":intersection_1_4_7" function="internal">
        <lane id=":intersection_1_4_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="806.000,2384.000 806.000,2416.000"/>
    </edge>
    <edge id=":intersection_1_4_8" function="internal">
        <lane id=":intersection_1_4_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="802.000,2384.000 800.875,2391.875 797.500,2397.500 797.161,2397.704"/>
    </edge>
    <edge id=":intersection_1_4_14" function="internal">
        <lane id=":intersection_1_4_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="797.161,2397.704 791.875,2400.875 784.000,2402.000"/>
    </edge>
    <edge id=":intersection_1_4_9" function="internal">
        <lane id=":intersection_1_4_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="784.000,2390.000 786.625,2389.625 788.500,2388.500 789.625,2386.625 790.000,2384.000"/>
    </edge>
    <edge id=":intersection_1_4_10" function="internal">
        <lane id=":intersection_1_4_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="784.000,2394.000 816.000,2394.000"/>
    </edge>
    <edge id=":intersection_1_4_11" function="internal">
        <lane id=":intersection_1_4_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="784.000,2398.000 791.875,2399.125 797.500,2402.500 797.704,2402.839"/>
    </edge>
    <edge id=":intersection_1_4_15" function="internal">
        <lane id=":intersection_1_4_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="797.704,2402.839 800.875,2408.125 802.000,2416.000"/>
    </edge>
    <edge id=":intersection_2_1_0" function="internal">
        <lane id=":intersection_2_1_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1590.000,616.000 1589.625,613.375 1588.500,611.500 1586.625,610.375 1584.000,610.000"/>
    </edge>
    <edge id=":intersection_2_1_1" function="internal">
        <lane id=":intersection_2_1_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1594.000,616.000 1594.000,584.000"/>
    </edge>
    <edge id=":intersection_2_1_2" function="internal">
        <lane id=":intersection_2_1_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1598.000,616.000 1599.125,608.125 1602.500,602.500 1602.839,602.296"/>
    </edge>
    <edge id=":intersection_2_1_12" function="internal">
        <lane id=":intersection_2_1_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1602.839,602.296 1608.125,599.125 1616.000,598.000"/>
    </edge>
    <edge id=":intersection_2_1_3" function="internal">
        <lane id=":intersection_2_1_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1616.000,610.000 1613.375,610.375 1611.500,611.500 1610.375,613.375 1610.000,616.000"/>
    </edge>
    <edge id=":intersection_2_1_4" function="internal">
        <lane id=":intersection_2_1_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1616.000,606.000 1584.000,606.000"/>
    </edge>
    <edge id=":intersection_2_1_5" function="internal">
        <lane id=":intersection_2_1_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1616.000,602.000 1608.125,600.875 1602.500,597.500 1602.296,597.161"/>
    </edge>
    <edge id=":intersection_2_1_13" function="internal">
        <lane id=":intersection_2_1_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1602.296,597.161 1599.125,591.875 1598.000,584.000"/>
    </edge>
    <edge id=":intersection_2_1_6" function="internal">
        <lane id=":intersection_2_1_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1610.000,584.000 1610.375,586.625 1611.500,588.500 1613.375,589.625 1616.000,590.000"/>
    </edge>
    <edge id=":intersection_2_1_7" function="internal">
        <lane id=":intersection_2_1_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1606.000,584.000 1606.000,616.000"/>
    </edge>
    <edge id=":intersection_2_1_8" function="internal">
        <lane id=":intersection_2_1_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1602.000,584.000 1600.875,591.875 1597.500,597.500 1597.161,597.704"/>
    </edge>
    <edge id=":intersection_2_1_14" function="internal">
        <lane id=":intersection_2_1_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1597.161,597.704 1591.875,600.875 1584.000,602.000"/>
    </edge>
    <edge id=":intersection_2_1_9" function="internal">
        <lane id=":intersection_2_1_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1584.000,590.000 1586.625,589.625 1588.500,588.500 1589.625,586.625 1590.000,584.000"/>
    </edge>
    <edge id=":intersection_2_1_10" function="internal">
        <lane id=":intersection_2_1_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1584.000,594.000 1616.000,594.000"/>
    </edge>
    <edge id=":intersection_2_1_11" function="internal">
        <lane id=":intersection_2_1_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1584.000,598.000 1591.875,599.125 1597.500,602.500 1597.704,602.839"/>
    </edge>
    <edge id=":intersection_2_1_15" function="internal">
        <lane id=":intersection_2_1_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1597.704,602.839 1600.875,608.125 1602.000,616.000"/>
    </edge>
    <edge id=":intersection_2_2_0" function="internal">
        <lane id=":intersection_2_2_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1590.000,1216.000 1589.625,1213.375 1588.500,1211.500 1586.625,1210.375 1584.000,1210.000"/>
    </edge>
    <edge id=":intersection_2_2_1" function="internal">
        <lane id=":intersection_2_2_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1594.000,1216.000 1594.000,1184.000"/>
    </edge>
    <edge id=":intersection_2_2_2" function="internal">
        <lane id=":intersection_2_2_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1598.000,1216.000 1599.125,1208.125 1602.500,1202.500 1602.839,1202.296"/>
    </edge>
    <edge id=":intersection_2_2_12" function="internal">
        <lane id=":intersection_2_2_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1602.839,1202.296 1608.125,1199.125 1616.000,1198.000"/>
    </edge>
    <edge id=":intersection_2_2_3" function="internal">
        <lane id=":intersection_2_2_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1616.000,1210.000 1613.375,1210.375 1611.500,1211.500 1610.375,1213.375 1610.000,1216.000"/>
    </edge>
    <edge id=":intersection_2_2_4" function="internal">
        <lane id=":intersection_2_2_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1616.000,1206.000 1584.000,1206.000"/>
    </edge>
    <edge id=":intersection_2_2_5" function="internal">
        <lane id=":intersection_2_2_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1616.000,1202.000 1608.125,1200.875 1602.500,1197.500 1602.296,1197.161"/>
    </edge>
    <edge id=":intersection_2_2_13" function="internal">
        <lane id=":intersection_2_2_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1602.296,1197.161 1599.125,1191.875 1598.000,1184.000"/>
    </edge>
    <edge id=":intersection_2_2_6" function="internal">
        <lane id=":intersection_2_2_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1610.000,1184.000 1610.375,1186.625 1611.500,1188.500 1613.375,1189.625 1616.000,1190.000"/>
    </edge>
    <edge id=":intersection_2_2_7" function="internal">
        <lane id=":intersection_2_2_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1606.000,1184.000 1606.000,1216.000"/>
    </edge>
    <edge id=":intersection_2_2_8" function="internal">
        <lane id=":intersection_2_2_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1602.000,1184.000 1600.875,1191.875 1597.500,1197.500 1597.161,1197.704"/>
    </edge>
    <edge id=":intersection_2_2_14" function="internal">
        <lane id=":intersection_2_2_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1597.161,1197.704 1591.875,1200.875 1584.000,1202.000"/>
    </edge>
    <edge id=":intersection_2_2_9" function="internal">
        <lane id=":intersection_2_2_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1584.000,1190.000 1586.625,1189.625 1588.500,1188.500 1589.625,1186.625 1590.000,1184.000"/>
    </edge>
    <edge id=":intersection_2_2_10" function="internal">
        <lane id=":intersection_2_2_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1584.000,1194.000 1616.000,1194.000"/>
    </edge>
    <edge id=":intersection_2_2_11" function="internal">
        <lane id=":intersection_2_2_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1584.000,1198.000 1591.875,1199.125 1597.500,1202.500 1597.704,1202.839"/>
    </edge>
    <edge id=":intersection_2_2_15" function="internal">
        <lane id=":intersection_2_2_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1597.704,1202.839 1600.875,1208.125 1602.000,1216.000"/>
    </edge>
    <edge id=":intersection_2_3_0" function="internal">
        <lane id=":intersection_2_3_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1590.000,1816.000 1589.625,1813.375 1588.500,1811.500 1586.625,1810.375 1584.000,1810.000"/>
    </edge>
    <edge id=":intersection_2_3_1" function="internal">
        <lane id=":intersection_2_3_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1594.000,1816.000 1594.000,1784.000"/>
    </edge>
    <edge id=":intersection_2_3_2" function="internal">
        <lane id=":intersection_2_3_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1598.000,1816.000 1599.125,1808.125 1602.500,1802.500 1602.839,1802.296"/>
    </edge>
    <edge id=":intersection_2_3_12" function="internal">
        <lane id=":intersection_2_3_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1602.839,1802.296 1608.125,1799.125 1616.000,1798.000"/>
    </edge>
    <edge id=":intersection_2_3_3" function="internal">
        <lane id=":intersection_2_3_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1616.000,1810.000 1613.375,1810.375 1611.500,1811.500 1610.375,1813.375 1610.000,1816.000"/>
    </edge>
    <edge id=":intersection_2_3_4" function="internal">
        <lane id=":intersection_2_3_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1616.000,1806.000 1584.000,1806.000"/>
    </edge>
    <edge id=":intersection_2_3_5" function="internal">
        <lane id=":intersection_2_3_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1616.000,1802.000 1608.125,1800.875 1602.500,1797.500 1602.296,1797.161"/>
    </edge>
    <edge id=":intersection_2_3_13" function="internal">
        <lane id=":intersection_2_3_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1602.296,1797.161 1599.125,1791.875 1598.000,1784.000"/>
    </edge>
    <edge id=":intersection_2_3_6" function="internal">
        <lane id=":intersection_2_3_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1610.000,1784.000 1610.375,1786.625 1611.500,1788.500 1613.375,1789.625 1616.000,1790.000"/>
    </edge>
    <edge id=":intersection_2_3_7" function="internal">
        <lane id=":intersection_2_3_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1606.000,1784.000 1606.000,1816.000"/>
    </edge>
    <edge id=":intersection_2_3_8" function="internal">
        <lane id=":intersection_2_3_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1602.000,1784.000 1600.875,1791.875 1597.500,1797.500 1597.161,1797.704"/>
    </edge>
    <edge id=":intersection_2_3_14" function="internal">
        <lane id=":intersection_2_3_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1597.161,1797.704 1591.875,1800.875 1584.000,1802.000"/>
    </edge>
    <edge id=":intersection_2_3_9" function="internal">
        <lane id=":intersection_2_3_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1584.000,1790.000 1586.625,1789.625 1588.500,1788.500 1589.625,1786.625 1590.000,1784.000"/>
    </edge>
    <edge id=":intersection_2_3_10" function="internal">
        <lane id=":intersection_2_3_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1584.000,1794.000 1616.000,1794.000"/>
    </edge>
    <edge id=":intersection_2_3_11" function="internal">
        <lane id=":intersection_2_3_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1584.000,1798.000 1591.875,1799.125 1597.500,1802.500 1597.704,1802.839"/>
    </edge>
    <edge id=":intersection_2_3_15" function="internal">
        <lane id=":intersection_2_3_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1597.704,1802.839 1600.875,1808.125 1602.000,1816.000"/>
    </edge>
    <edge id=":intersection_2_4_0" function="internal">
        <lane id=":intersection_2_4_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1590.000,2416.000 1589.625,2413.375 1588.500,2411.500 1586.625,2410.375 1584.000,2410.000"/>
    </edge>
    <edge id=":intersection_2_4_1" function="internal">
        <lane id=":intersection_2_4_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1594.000,2416.000 1594.000,2384.000"/>
    </edge>
    <edge id=":intersection_2_4_2" function="internal">
        <lane id=":intersection_2_4_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1598.000,2416.000 1599.125,2408.125 1602.500,2402.500 1602.839,2402.296"/>
    </edge>
    <edge id=":intersection_2_4_12" function="internal">
        <lane id=":intersection_2_4_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1602.839,2402.296 1608.125,2399.125 1616.000,2398.000"/>
    </edge>
    <edge id=":intersection_2_4_3" function="internal">
        <lane id=":intersection_2_4_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1616.000,2410.000 1613.375,2410.375 1611.500,2411.500 1610.375,2413.375 1610.000,2416.000"/>
    </edge>
    <edge id=":intersection_2_4_4" function="internal">
        <lane id=":intersection_2_4_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1616.000,2406.000 1584.000,2406.000"/>
    </edge>
    <edge id=":intersection_2_4_5" function="internal">
        <lane id=":intersection_2_4_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1616.000,2402.000 1608.125,2400.875 1602.500,2397.500 1602.296,2397.161"/>
    </edge>
    <edge id=":intersection_2_4_13" function="internal">
        <lane id=":intersection_2_4_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1602.296,2397.161 1599.125,2391.875 1598.000,2384.000"/>
    </edge>
    <edge id=":intersection_2_4_6" function="internal">
        <lane id=":intersection_2_4_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1610.000,2384.000 1610.375,2386.625 1611.500,2388.500 1613.375,2389.625 1616.000,2390.000"/>
    </edge>
    <edge id=":intersection_2_4_7" function="internal">
        <lane id=":intersection_2_4_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1606.000,2384.000 1606.000,2416.000"/>
    </edge>
    <edge id=":intersection_2_4_8" function="internal">
        <lane id=":intersection_2_4_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1602.000,2384.000 1600.875,2391.875 1597.500,2397.500 1597.161,2397.704"/>
    </edge>
    <edge id=":intersection_2_4_14" function="internal">
        <lane id=":intersection_2_4_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1597.161,2397.704 1591.875,2400.875 1584.000,2402.000"/>
    </edge>
    <edge id=":intersection_2_4_9" function="internal">
        <lane id=":intersection_2_4_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="1584.000,2390.000 1586.625,2389.625 1588.500,2388.500 1589.625,2386.625 1590.000,2384.000"/>
    </edge>
    <edge id=":intersection_2_4_10" function="internal">
        <lane id=":intersection_2_4_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="1584.000,2394.000 1616.000,2394.000"/>
    </edge>
    <edge id=":intersection_2_4_11" function="internal">
        <lane id=":intersection_2_4_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="1584.000,2398.000 1591.875,2399.125 1597.500,2402.500 1597.704,2402.839"/>
    </edge>
    <edge id=":intersection_2_4_15" function="internal">
        <lane id=":intersection_2_4_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="1597.704,2402.839 1600.875,2408.125 1602.000,2416.000"/>
    </edge>
    <edge id=":intersection_3_1_0" function="internal">
        <lane id=":intersection_3_1_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2390.000,616.000 2389.625,613.375 2388.500,611.500 2386.625,610.375 2384.000,610.000"/>
    </edge>
    <edge id=":intersection_3_1_1" function="internal">
        <lane id=":intersection_3_1_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2394.000,616.000 2394.000,584.000"/>
    </edge>
    <edge id=":intersection_3_1_2" function="internal">
        <lane id=":intersection_3_1_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2398.000,616.000 2399.125,608.125 2402.500,602.500 2402.839,602.296"/>
    </edge>
    <edge id=":intersection_3_1_12" function="internal">
        <lane id=":intersection_3_1_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2402.839,602.296 2408.125,599.125 2416.000,598.000"/>
    </edge>
    <edge id=":intersection_3_1_3" function="internal">
        <lane id=":intersection_3_1_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2416.000,610.000 2413.375,610.375 2411.500,611.500 2410.375,613.375 2410.000,616.000"/>
    </edge>
    <edge id=":intersection_3_1_4" function="internal">
        <lane id=":intersection_3_1_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2416.000,606.000 2384.000,606.000"/>
    </edge>
    <edge id=":intersection_3_1_5" function="internal">
        <lane id=":intersection_3_1_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2416.000,602.000 2408.125,600.875 2402.500,597.500 2402.296,597.161"/>
    </edge>
    <edge id=":intersection_3_1_13" function="internal">
        <lane id=":intersection_3_1_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2402.296,597.161 2399.125,591.875 2398.000,584.000"/>
    </edge>
    <edge id=":intersection_3_1_6" function="internal">
        <lane id=":intersection_3_1_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2410.000,584.000 2410.375,586.625 2411.500,588.500 2413.375,589.625 2416.000,590.000"/>
    </edge>
    <edge id=":intersection_3_1_7" function="internal">
        <lane id=":intersection_3_1_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2406.000,584.000 2406.000,616.000"/>
    </edge>
    <edge id=":intersection_3_1_8" function="internal">
        <lane id=":intersection_3_1_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2402.000,584.000 2400.875,591.875 2397.500,597.500 2397.161,597.704"/>
    </edge>
    <edge id=":intersection_3_1_14" function="internal">
        <lane id=":intersection_3_1_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2397.161,597.704 2391.875,600.875 2384.000,602.000"/>
    </edge>
    <edge id=":intersection_3_1_9" function="internal">
        <lane id=":intersection_3_1_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2384.000,590.000 2386.625,589.625 2388.500,588.500 2389.625,586.625 2390.000,584.000"/>
    </edge>
    <edge id=":intersection_3_1_10" function="internal">
        <lane id=":intersection_3_1_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2384.000,594.000 2416.000,594.000"/>
    </edge>
    <edge id=":intersection_3_1_11" function="internal">
        <lane id=":intersection_3_1_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2384.000,598.000 2391.875,599.125 2397.500,602.500 2397.704,602.839"/>
    </edge>
    <edge id=":intersection_3_1_15" function="internal">
        <lane id=":intersection_3_1_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2397.704,602.839 2400.875,608.125 2402.000,616.000"/>
    </edge>
    <edge id=":intersection_3_2_0" function="internal">
        <lane id=":intersection_3_2_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2390.000,1216.000 2389.625,1213.375 2388.500,1211.500 2386.625,1210.375 2384.000,1210.000"/>
    </edge>
    <edge id=":intersection_3_2_1" function="internal">
        <lane id=":intersection_3_2_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2394.000,1216.000 2394.000,1184.000"/>
    </edge>
    <edge id=":intersection_3_2_2" function="internal">
        <lane id=":intersection_3_2_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2398.000,1216.000 2399.125,1208.125 2402.500,1202.500 2402.839,1202.296"/>
    </edge>
    <edge id=":intersection_3_2_12" function="internal">
        <lane id=":intersection_3_2_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2402.839,1202.296 2408.125,1199.125 2416.000,1198.000"/>
    </edge>
    <edge id=":intersection_3_2_3" function="internal">
        <lane id=":intersection_3_2_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2416.000,1210.000 2413.375,1210.375 2411.500,1211.500 2410.375,1213.375 2410.000,1216.000"/>
    </edge>
    <edge id=":intersection_3_2_4" function="internal">
        <lane id=":intersection_3_2_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2416.000,1206.000 2384.000,1206.000"/>
    </edge>
    <edge id=":intersection_3_2_5" function="internal">
        <lane id=":intersection_3_2_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2416.000,1202.000 2408.125,1200.875 2402.500,1197.500 2402.296,1197.161"/>
    </edge>
    <edge id=":intersection_3_2_13" function="internal">
        <lane id=":intersection_3_2_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2402.296,1197.161 2399.125,1191.875 2398.000,1184.000"/>
    </edge>
    <edge id=":intersection_3_2_6" function="internal">
        <lane id=":intersection_3_2_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2410.000,1184.000 2410.375,1186.625 2411.500,1188.500 2413.375,1189.625 2416.000,1190.000"/>
    </edge>
    <edge id=":intersection_3_2_7" function="internal">
        <lane id=":intersection_3_2_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2406.000,1184.000 2406.000,1216.000"/>
    </edge>
    <edge id=":intersection_3_2_8" function="internal">
        <lane id=":intersection_3_2_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2402.000,1184.000 2400.875,1191.875 2397.500,1197.500 2397.161,1197.704"/>
    </edge>
    <edge id=":intersection_3_2_14" function="internal">
        <lane id=":intersection_3_2_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2397.161,1197.704 2391.875,1200.875 2384.000,1202.000"/>
    </edge>
    <edge id=":intersection_3_2_9" function="internal">
        <lane id=":intersection_3_2_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2384.000,1190.000 2386.625,1189.625 2388.500,1188.500 2389.625,1186.625 2390.000,1184.000"/>
    </edge>
    <edge id=":intersection_3_2_10" function="internal">
        <lane id=":intersection_3_2_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2384.000,1194.000 2416.000,1194.000"/>
    </edge>
    <edge id=":intersection_3_2_11" function="internal">
        <lane id=":intersection_3_2_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2384.000,1198.000 2391.875,1199.125 2397.500,1202.500 2397.704,1202.839"/>
    </edge>
    <edge id=":intersection_3_2_15" function="internal">
        <lane id=":intersection_3_2_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2397.704,1202.839 2400.875,1208.125 2402.000,1216.000"/>
    </edge>
    <edge id=":intersection_3_3_0" function="internal">
        <lane id=":intersection_3_3_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2390.000,1816.000 2389.625,1813.375 2388.500,1811.500 2386.625,1810.375 2384.000,1810.000"/>
    </edge>
    <edge id=":intersection_3_3_1" function="internal">
        <lane id=":intersection_3_3_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2394.000,1816.000 2394.000,1784.000"/>
    </edge>
    <edge id=":intersection_3_3_2" function="internal">
        <lane id=":intersection_3_3_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2398.000,1816.000 2399.125,1808.125 2402.500,1802.500 2402.839,1802.296"/>
    </edge>
    <edge id=":intersection_3_3_12" function="internal">
        <lane id=":intersection_3_3_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2402.839,1802.296 2408.125,1799.125 2416.000,1798.000"/>
    </edge>
    <edge id=":intersection_3_3_3" function="internal">
        <lane id=":intersection_3_3_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2416.000,1810.000 2413.375,1810.375 2411.500,1811.500 2410.375,1813.375 2410.000,1816.000"/>
    </edge>
    <edge id=":intersection_3_3_4" function="internal">
        <lane id=":intersection_3_3_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2416.000,1806.000 2384.000,1806.000"/>
    </edge>
    <edge id=":intersection_3_3_5" function="internal">
        <lane id=":intersection_3_3_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2416.000,1802.000 2408.125,1800.875 2402.500,1797.500 2402.296,1797.161"/>
    </edge>
    <edge id=":intersection_3_3_13" function="internal">
        <lane id=":intersection_3_3_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2402.296,1797.161 2399.125,1791.875 2398.000,1784.000"/>
    </edge>
    <edge id=":intersection_3_3_6" function="internal">
        <lane id=":intersection_3_3_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2410.000,1784.000 2410.375,1786.625 2411.500,1788.500 2413.375,1789.625 2416.000,1790.000"/>
    </edge>
    <edge id=":intersection_3_3_7" function="internal">
        <lane id=":intersection_3_3_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2406.000,1784.000 2406.000,1816.000"/>
    </edge>
    <edge id=":intersection_3_3_8" function="internal">
        <lane id=":intersection_3_3_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2402.000,1784.000 2400.875,1791.875 2397.500,1797.500 2397.161,1797.704"/>
    </edge>
    <edge id=":intersection_3_3_14" function="internal">
        <lane id=":intersection_3_3_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2397.161,1797.704 2391.875,1800.875 2384.000,1802.000"/>
    </edge>
    <edge id=":intersection_3_3_9" function="internal">
        <lane id=":intersection_3_3_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2384.000,1790.000 2386.625,1789.625 2388.500,1788.500 2389.625,1786.625 2390.000,1784.000"/>
    </edge>
    <edge id=":intersection_3_3_10" function="internal">
        <lane id=":intersection_3_3_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2384.000,1794.000 2416.000,1794.000"/>
    </edge>
    <edge id=":intersection_3_3_11" function="internal">
        <lane id=":intersection_3_3_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2384.000,1798.000 2391.875,1799.125 2397.500,1802.500 2397.704,1802.839"/>
    </edge>
    <edge id=":intersection_3_3_15" function="internal">
        <lane id=":intersection_3_3_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2397.704,1802.839 2400.875,1808.125 2402.000,1816.000"/>
    </edge>
    <edge id=":intersection_3_4_0" function="internal">
        <lane id=":intersection_3_4_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2390.000,2416.000 2389.625,2413.375 2388.500,2411.500 2386.625,2410.375 2384.000,2410.000"/>
    </edge>
    <edge id=":intersection_3_4_1" function="internal">
        <lane id=":intersection_3_4_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2394.000,2416.000 2394.000,2384.000"/>
    </edge>
    <edge id=":intersection_3_4_2" function="internal">
        <lane id=":intersection_3_4_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2398.000,2416.000 2399.125,2408.125 2402.500,2402.500 2402.839,2402.296"/>
    </edge>
    <edge id=":intersection_3_4_12" function="internal">
        <lane id=":intersection_3_4_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2402.839,2402.296 2408.125,2399.125 2416.000,2398.000"/>
    </edge>
    <edge id=":intersection_3_4_3" function="internal">
        <lane id=":intersection_3_4_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2416.000,2410.000 2413.375,2410.375 2411.500,2411.500 2410.375,2413.375 2410.000,2416.000"/>
    </edge>
    <edge id=":intersection_3_4_4" function="internal">
        <lane id=":intersection_3_4_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2416.000,2406.000 2384.000,2406.000"/>
    </edge>
    <edge id=":intersection_3_4_5" function="internal">
        <lane id=":intersection_3_4_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2416.000,2402.000 2408.125,2400.875 2402.500,2397.500 2402.296,2397.161"/>
    </edge>
    <edge id=":intersection_3_4_13" function="internal">
        <lane id=":intersection_3_4_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2402.296,2397.161 2399.125,2391.875 2398.000,2384.000"/>
    </edge>
    <edge id=":intersection_3_4_6" function="internal">
        <lane id=":intersection_3_4_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2410.000,2384.000 2410.375,2386.625 2411.500,2388.500 2413.375,2389.625 2416.000,2390.000"/>
    </edge>
    <edge id=":intersection_3_4_7" function="internal">
        <lane id=":intersection_3_4_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2406.000,2384.000 2406.000,2416.000"/>
    </edge>
    <edge id=":intersection_3_4_8" function="internal">
        <lane id=":intersection_3_4_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2402.000,2384.000 2400.875,2391.875 2397.500,2397.500 2397.161,2397.704"/>
    </edge>
    <edge id=":intersection_3_4_14" function="internal">
        <lane id=":intersection_3_4_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2397.161,2397.704 2391.875,2400.875 2384.000,2402.000"/>
    </edge>
    <edge id=":intersection_3_4_9" function="internal">
        <lane id=":intersection_3_4_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="2384.000,2390.000 2386.625,2389.625 2388.500,2388.500 2389.625,2386.625 2390.000,2384.000"/>
    </edge>
    <edge id=":intersection_3_4_10" function="internal">
        <lane id=":intersection_3_4_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="2384.000,2394.000 2416.000,2394.000"/>
    </edge>
    <edge id=":intersection_3_4_11" function="internal">
        <lane id=":intersection_3_4_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="2384.000,2398.000 2391.875,2399.125 2397.500,2402.500 2397.704,2402.839"/>
    </edge>
    <edge id=":intersection_3_4_15" function="internal">
        <lane id=":intersection_3_4_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="2397.704,2402.839 2400.875,2408.125 2402.000,2416.000"/>
    </edge>
    <edge id=":intersection_4_1_0" function="internal">
        <lane id=":intersection_4_1_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3190.000,616.000 3189.625,613.375 3188.500,611.500 3186.625,610.375 3184.000,610.000"/>
    </edge>
    <edge id=":intersection_4_1_1" function="internal">
        <lane id=":intersection_4_1_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3194.000,616.000 3194.000,584.000"/>
    </edge>
    <edge id=":intersection_4_1_2" function="internal">
        <lane id=":intersection_4_1_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3198.000,616.000 3199.125,608.125 3202.500,602.500 3202.839,602.296"/>
    </edge>
    <edge id=":intersection_4_1_12" function="internal">
        <lane id=":intersection_4_1_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3202.839,602.296 3208.125,599.125 3216.000,598.000"/>
    </edge>
    <edge id=":intersection_4_1_3" function="internal">
        <lane id=":intersection_4_1_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3216.000,610.000 3213.375,610.375 3211.500,611.500 3210.375,613.375 3210.000,616.000"/>
    </edge>
    <edge id=":intersection_4_1_4" function="internal">
        <lane id=":intersection_4_1_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3216.000,606.000 3184.000,606.000"/>
    </edge>
    <edge id=":intersection_4_1_5" function="internal">
        <lane id=":intersection_4_1_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3216.000,602.000 3208.125,600.875 3202.500,597.500 3202.296,597.161"/>
    </edge>
    <edge id=":intersection_4_1_13" function="internal">
        <lane id=":intersection_4_1_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3202.296,597.161 3199.125,591.875 3198.000,584.000"/>
    </edge>
    <edge id=":intersection_4_1_6" function="internal">
        <lane id=":intersection_4_1_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3210.000,584.000 3210.375,586.625 3211.500,588.500 3213.375,589.625 3216.000,590.000"/>
    </edge>
    <edge id=":intersection_4_1_7" function="internal">
        <lane id=":intersection_4_1_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3206.000,584.000 3206.000,616.000"/>
    </edge>
    <edge id=":intersection_4_1_8" function="internal">
        <lane id=":intersection_4_1_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3202.000,584.000 3200.875,591.875 3197.500,597.500 3197.161,597.704"/>
    </edge>
    <edge id=":intersection_4_1_14" function="internal">
        <lane id=":intersection_4_1_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3197.161,597.704 3191.875,600.875 3184.000,602.000"/>
    </edge>
    <edge id=":intersection_4_1_9" function="internal">
        <lane id=":intersection_4_1_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3184.000,590.000 3186.625,589.625 3188.500,588.500 3189.625,586.625 3190.000,584.000"/>
    </edge>
    <edge id=":intersection_4_1_10" function="internal">
        <lane id=":intersection_4_1_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3184.000,594.000 3216.000,594.000"/>
    </edge>
    <edge id=":intersection_4_1_11" function="internal">
        <lane id=":intersection_4_1_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3184.000,598.000 3191.875,599.125 3197.500,602.500 3197.704,602.839"/>
    </edge>
    <edge id=":intersection_4_1_15" function="internal">
        <lane id=":intersection_4_1_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3197.704,602.839 3200.875,608.125 3202.000,616.000"/>
    </edge>
    <edge id=":intersection_4_2_0" function="internal">
        <lane id=":intersection_4_2_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3190.000,1216.000 3189.625,1213.375 3188.500,1211.500 3186.625,1210.375 3184.000,1210.000"/>
    </edge>
    <edge id=":intersection_4_2_1" function="internal">
        <lane id=":intersection_4_2_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3194.000,1216.000 3194.000,1184.000"/>
    </edge>
    <edge id=":intersection_4_2_2" function="internal">
        <lane id=":intersection_4_2_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3198.000,1216.000 3199.125,1208.125 3202.500,1202.500 3202.839,1202.296"/>
    </edge>
    <edge id=":intersection_4_2_12" function="internal">
        <lane id=":intersection_4_2_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3202.839,1202.296 3208.125,1199.125 3216.000,1198.000"/>
    </edge>
    <edge id=":intersection_4_2_3" function="internal">
        <lane id=":intersection_4_2_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3216.000,1210.000 3213.375,1210.375 3211.500,1211.500 3210.375,1213.375 3210.000,1216.000"/>
    </edge>
    <edge id=":intersection_4_2_4" function="internal">
        <lane id=":intersection_4_2_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3216.000,1206.000 3184.000,1206.000"/>
    </edge>
    <edge id=":intersection_4_2_5" function="internal">
        <lane id=":intersection_4_2_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3216.000,1202.000 3208.125,1200.875 3202.500,1197.500 3202.296,1197.161"/>
    </edge>
    <edge id=":intersection_4_2_13" function="internal">
        <lane id=":intersection_4_2_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3202.296,1197.161 3199.125,1191.875 3198.000,1184.000"/>
    </edge>
    <edge id=":intersection_4_2_6" function="internal">
        <lane id=":intersection_4_2_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3210.000,1184.000 3210.375,1186.625 3211.500,1188.500 3213.375,1189.625 3216.000,1190.000"/>
    </edge>
    <edge id=":intersection_4_2_7" function="internal">
        <lane id=":intersection_4_2_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3206.000,1184.000 3206.000,1216.000"/>
    </edge>
    <edge id=":intersection_4_2_8" function="internal">
        <lane id=":intersection_4_2_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3202.000,1184.000 3200.875,1191.875 3197.500,1197.500 3197.161,1197.704"/>
    </edge>
    <edge id=":intersection_4_2_14" function="internal">
        <lane id=":intersection_4_2_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3197.161,1197.704 3191.875,1200.875 3184.000,1202.000"/>
    </edge>
    <edge id=":intersection_4_2_9" function="internal">
        <lane id=":intersection_4_2_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3184.000,1190.000 3186.625,1189.625 3188.500,1188.500 3189.625,1186.625 3190.000,1184.000"/>
    </edge>
    <edge id=":intersection_4_2_10" function="internal">
        <lane id=":intersection_4_2_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3184.000,1194.000 3216.000,1194.000"/>
    </edge>
    <edge id=":intersection_4_2_11" function="internal">
        <lane id=":intersection_4_2_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3184.000,1198.000 3191.875,1199.125 3197.500,1202.500 3197.704,1202.839"/>
    </edge>
    <edge id=":intersection_4_2_15" function="internal">
        <lane id=":intersection_4_2_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3197.704,1202.839 3200.875,1208.125 3202.000,1216.000"/>
    </edge>
    <edge id=":intersection_4_3_0" function="internal">
        <lane id=":intersection_4_3_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3190.000,1816.000 3189.625,1813.375 3188.500,1811.500 3186.625,1810.375 3184.000,1810.000"/>
    </edge>
    <edge id=":intersection_4_3_1" function="internal">
        <lane id=":intersection_4_3_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3194.000,1816.000 3194.000,1784.000"/>
    </edge>
    <edge id=":intersection_4_3_2" function="internal">
        <lane id=":intersection_4_3_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3198.000,1816.000 3199.125,1808.125 3202.500,1802.500 3202.839,1802.296"/>
    </edge>
    <edge id=":intersection_4_3_12" function="internal">
        <lane id=":intersection_4_3_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3202.839,1802.296 3208.125,1799.125 3216.000,1798.000"/>
    </edge>
    <edge id=":intersection_4_3_3" function="internal">
        <lane id=":intersection_4_3_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3216.000,1810.000 3213.375,1810.375 3211.500,1811.500 3210.375,1813.375 3210.000,1816.000"/>
    </edge>
    <edge id=":intersection_4_3_4" function="internal">
        <lane id=":intersection_4_3_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3216.000,1806.000 3184.000,1806.000"/>
    </edge>
    <edge id=":intersection_4_3_5" function="internal">
        <lane id=":intersection_4_3_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3216.000,1802.000 3208.125,1800.875 3202.500,1797.500 3202.296,1797.161"/>
    </edge>
    <edge id=":intersection_4_3_13" function="internal">
        <lane id=":intersection_4_3_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3202.296,1797.161 3199.125,1791.875 3198.000,1784.000"/>
    </edge>
    <edge id=":intersection_4_3_6" function="internal">
        <lane id=":intersection_4_3_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3210.000,1784.000 3210.375,1786.625 3211.500,1788.500 3213.375,1789.625 3216.000,1790.000"/>
    </edge>
    <edge id=":intersection_4_3_7" function="internal">
        <lane id=":intersection_4_3_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3206.000,1784.000 3206.000,1816.000"/>
    </edge>
    <edge id=":intersection_4_3_8" function="internal">
        <lane id=":intersection_4_3_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3202.000,1784.000 3200.875,1791.875 3197.500,1797.500 3197.161,1797.704"/>
    </edge>
    <edge id=":intersection_4_3_14" function="internal">
        <lane id=":intersection_4_3_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3197.161,1797.704 3191.875,1800.875 3184.000,1802.000"/>
    </edge>
    <edge id=":intersection_4_3_9" function="internal">
        <lane id=":intersection_4_3_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3184.000,1790.000 3186.625,1789.625 3188.500,1788.500 3189.625,1786.625 3190.000,1784.000"/>
    </edge>
    <edge id=":intersection_4_3_10" function="internal">
        <lane id=":intersection_4_3_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3184.000,1794.000 3216.000,1794.000"/>
    </edge>
    <edge id=":intersection_4_3_11" function="internal">
        <lane id=":intersection_4_3_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3184.000,1798.000 3191.875,1799.125 3197.500,1802.500 3197.704,1802.839"/>
    </edge>
    <edge id=":intersection_4_3_15" function="internal">
        <lane id=":intersection_4_3_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3197.704,1802.839 3200.875,1808.125 3202.000,1816.000"/>
    </edge>
    <edge id=":intersection_4_4_0" function="internal">
        <lane id=":intersection_4_4_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3190.000,2416.000 3189.625,2413.375 3188.500,2411.500 3186.625,2410.375 3184.000,2410.000"/>
    </edge>
    <edge id=":intersection_4_4_1" function="internal">
        <lane id=":intersection_4_4_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3194.000,2416.000 3194.000,2384.000"/>
    </edge>
    <edge id=":intersection_4_4_2" function="internal">
        <lane id=":intersection_4_4_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3198.000,2416.000 3199.125,2408.125 3202.500,2402.500 3202.839,2402.296"/>
    </edge>
    <edge id=":intersection_4_4_12" function="internal">
        <lane id=":intersection_4_4_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3202.839,2402.296 3208.125,2399.125 3216.000,2398.000"/>
    </edge>
    <edge id=":intersection_4_4_3" function="internal">
        <lane id=":intersection_4_4_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3216.000,2410.000 3213.375,2410.375 3211.500,2411.500 3210.375,2413.375 3210.000,2416.000"/>
    </edge>
    <edge id=":intersection_4_4_4" function="internal">
        <lane id=":intersection_4_4_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3216.000,2406.000 3184.000,2406.000"/>
    </edge>
    <edge id=":intersection_4_4_5" function="internal">
        <lane id=":intersection_4_4_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3216.000,2402.000 3208.125,2400.875 3202.500,2397.500 3202.296,2397.161"/>
    </edge>
    <edge id=":intersection_4_4_13" function="internal">
        <lane id=":intersection_4_4_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3202.296,2397.161 3199.125,2391.875 3198.000,2384.000"/>
    </edge>
    <edge id=":intersection_4_4_6" function="internal">
        <lane id=":intersection_4_4_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3210.000,2384.000 3210.375,2386.625 3211.500,2388.500 3213.375,2389.625 3216.000,2390.000"/>
    </edge>
    <edge id=":intersection_4_4_7" function="internal">
        <lane id=":intersection_4_4_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3206.000,2384.000 3206.000,2416.000"/>
    </edge>
    <edge id=":intersection_4_4_8" function="internal">
        <lane id=":intersection_4_4_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3202.000,2384.000 3200.875,2391.875 3197.500,2397.500 3197.161,2397.704"/>
    </edge>
    <edge id=":intersection_4_4_14" function="internal">
        <lane id=":intersection_4_4_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3197.161,2397.704 3191.875,2400.875 3184.000,2402.000"/>
    </edge>
    <edge id=":intersection_4_4_9" function="internal">
        <lane id=":intersection_4_4_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="3184.000,2390.000 3186.625,2389.625 3188.500,2388.500 3189.625,2386.625 3190.000,2384.000"/>
    </edge>
    <edge id=":intersection_4_4_10" function="internal">
        <lane id=":intersection_4_4_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="3184.000,2394.000 3216.000,2394.000"/>
    </edge>
    <edge id=":intersection_4_4_11" function="internal">
        <lane id=":intersection_4_4_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="3184.000,2398.000 3191.875,2399.125 3197.500,2402.500 3197.704,2402.839"/>
    </edge>
    <edge id=":intersection_4_4_15" function="internal">
        <lane id=":intersection_4_4_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="3197.704,2402.839 3200.875,2408.125 3202.000,2416.000"/>
    </edge>

    <edge id="road_0_1_0" from="intersection_0_1" to="intersection_1_1" priority="-1">
        <lane id="road_0_1_0_0" index="0" speed="11.111" length="784.000" width="4.000" shape="0.000,590.000 784.000,590.000"/>
        <lane id="road_0_1_0_1" index="1" speed="11.111" length="784.000" width="4.000" shape="0.000,594.000 784.000,594.000"/>
        <lane id="road_0_1_0_2" index="2" speed="11.111" length="784.000" width="4.000" shape="0.000,598.000 784.000,598.000"/>
    </edge>
    <edge id="road_0_2_0" from="intersection_0_2" to="intersection_1_2" priority="-1">
        <lane id="road_0_2_0_0" index="0" speed="11.111" length="784.000" width="4.000" shape="0.000,1190.000 784.000,1190.000"/>
        <lane id="road_0_2_0_1" index="1" speed="11.111" length="784.000" width="4.000" shape="0.000,1194.000 784.000,1194.000"/>
        <lane id="road_0_2_0_2" index="2" speed="11.111" length="784.000" width="4.000" shape="0.000,1198.000 784.000,1198.000"/>
    </edge>
    <edge id="road_0_3_0" from="intersection_0_3" to="intersection_1_3" priority="-1">
        <lane id="road_0_3_0_0" index="0" speed="11.111" length="784.000" width="4.000" shape="0.000,1790.000 784.000,1790.000"/>
        <lane id="road_0_3_0_1" index="1" speed="11.111" length="784.000" width="4.000" shape="0.000,1794.000 784.000,1794.000"/>
        <lane id="road_0_3_0_2" index="2" speed="11.111" length="784.000" width="4.000" shape="0.000,1798.000 784.000,1798.000"/>
    </edge>
    <edge id="road_0_4_0" from="intersection_0_4" to="intersection_1_4" priority="-1">
        <lane id="road_0_4_0_0" index="0" speed="11.111" length="784.000" width="4.000" shape="0.000,2390.000 784.000,2390.000"/>
        <lane id="road_0_4_0_1" index="1" speed="11.111" length="784.000" width="4.000" shape="0.000,2394.000 784.000,2394.000"/>
        <lane id="road_0_4_0_2" index="2" speed="11.111" length="784.000" width="4.000" shape="0.000,2398.000 784.000,2398.000"/>
    </edge>
    <edge id="road_1_0_1" from="intersection_1_0" to="intersection_1_1" priority="-1">
        <lane id="road_1_0_1_0" index="0" speed="11.111" length="584.000" width="4.000" shape="810.000,0.000 810.000,584.000"/>
        <lane id="road_1_0_1_1" index="1" speed="11.111" length="584.000" width="4.000" shape="806.000,0.000 806.000,584.000"/>
        <lane id="road_1_0_1_2" index="2" speed="11.111" length="584.000" width="4.000" shape="802.000,0.000 802.000,584.000"/>
    </edge>
    <edge id="road_1_1_0" from="intersection_1_1" to="intersection_2_1" priority="-1">
        <lane id="road_1_1_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="816.000,590.000 1584.000,590.000"/>
        <lane id="road_1_1_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="816.000,594.000 1584.000,594.000"/>
        <lane id="road_1_1_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="816.000,598.000 1584.000,598.000"/>
    </edge>
    <edge id="road_1_1_1" from="intersection_1_1" to="intersection_1_2" priority="-1">
        <lane id="road_1_1_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="810.000,616.000 810.000,1184.000"/>
        <lane id="road_1_1_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="806.000,616.000 806.000,1184.000"/>
        <lane id="road_1_1_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="802.000,616.000 802.000,1184.000"/>
    </edge>
    <edge id="road_1_1_2" from="intersection_1_1" to="intersection_0_1" priority="-1">
        <lane id="road_1_1_2_0" index="0" speed="11.111" length="784.000" width="4.000" shape="784.000,610.000 0.000,610.000"/>
        <lane id="road_1_1_2_1" index="1" speed="11.111" length="784.000" width="4.000" shape="784.000,606.000 0.000,606.000"/>
        <lane id="road_1_1_2_2" index="2" speed="11.111" length="784.000" width="4.000" shape="784.000,602.000 0.000,602.000"/>
    </edge>
    <edge id="road_1_1_3" from="intersection_1_1" to="intersection_1_0" priority="-1">
        <lane id="road_1_1_3_0" index="0" speed="11.111" length="584.000" width="4.000" shape="790.000,584.000 790.000,0.000"/>
        <lane id="road_1_1_3_1" index="1" speed="11.111" length="584.000" width="4.000" shape="794.000,584.000 794.000,0.000"/>
        <lane id="road_1_1_3_2" index="2" speed="11.111" length="584.000" width="4.000" shape="798.000,584.000 798.000,0.000"/>
    </edge>
    <edge id="road_1_2_0" from="intersection_1_2" to="intersection_2_2" priority="-1">
        <lane id="road_1_2_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="816.000,1190.000 1584.000,1190.000"/>
        <lane id="road_1_2_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="816.000,1194.000 1584.000,1194.000"/>
        <lane id="road_1_2_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="816.000,1198.000 1584.000,1198.000"/>
    </edge>
    <edge id="road_1_2_1" from="intersection_1_2" to="intersection_1_3" priority="-1">
        <lane id="road_1_2_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="810.000,1216.000 810.000,1784.000"/>
        <lane id="road_1_2_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="806.000,1216.000 806.000,1784.000"/>
        <lane id="road_1_2_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="802.000,1216.000 802.000,1784.000"/>
    </edge>
    <edge id="road_1_2_2" from="intersection_1_2" to="intersection_0_2" priority="-1">
        <lane id="road_1_2_2_0" index="0" speed="11.111" length="784.000" width="4.000" shape="784.000,1210.000 0.000,1210.000"/>
        <lane id="road_1_2_2_1" index="1" speed="11.111" length="784.000" width="4.000" shape="784.000,1206.000 0.000,1206.000"/>
        <lane id="road_1_2_2_2" index="2" speed="11.111" length="784.000" width="4.000" shape="784.000,1202.000 0.000,1202.000"/>
    </edge>
    <edge id="road_1_2_3" from="intersection_1_2" to="intersection_1_1" priority="-1">
        <lane id="road_1_2_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="790.000,1184.000 790.000,616.000"/>
        <lane id="road_1_2_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="794.000,1184.000 794.000,616.000"/>
        <lane id="road_1_2_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="798.000,1184.000 798.000,616.000"/>
    </edge>
    <edge id="road_1_3_0" from="intersection_1_3" to="intersection_2_3" priority="-1">
        <lane id="road_1_3_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="816.000,1790.000 1584.000,1790.000"/>
        <lane id="road_1_3_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="816.000,1794.000 1584.000,1794.000"/>
        <lane id="road_1_3_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="816.000,1798.000 1584.000,1798.000"/>
    </edge>
    <edge id="road_1_3_1" from="intersection_1_3" to="intersection_1_4" priority="-1">
        <lane id="road_1_3_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="810.000,1816.000 810.000,2384.000"/>
        <lane id="road_1_3_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="806.000,1816.000 806.000,2384.000"/>
        <lane id="road_1_3_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="802.000,1816.000 802.000,2384.000"/>
    </edge>
    <edge id="road_1_3_2" from="intersection_1_3" to="intersection_0_3" priority="-1">
        <lane id="road_1_3_2_0" index="0" speed="11.111" length="784.000" width="4.000" shape="784.000,1810.000 0.000,1810.000"/>
        <lane id="road_1_3_2_1" index="1" speed="11.111" length="784.000" width="4.000" shape="784.000,1806.000 0.000,1806.000"/>
        <lane id="road_1_3_2_2" index="2" speed="11.111" length="784.000" width="4.000" shape="784.000,1802.000 0.000,1802.000"/>
    </edge>
    <edge id="road_1_3_3" from="intersection_1_3" to="intersection_1_2" priority="-1">
        <lane id="road_1_3_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="790.000,1784.000 790.000,1216.000"/>
        <lane id="road_1_3_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="794.000,1784.000 794.000,1216.000"/>
        <lane id="road_1_3_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="798.000,1784.000 798.000,1216.000"/>
    </edge>
    <edge id="road_1_4_0" from="intersection_1_4" to="intersection_2_4" priority="-1">
        <lane id="road_1_4_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="816.000,2390.000 1584.000,2390.000"/>
        <lane id="road_1_4_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="816.000,2394.000 1584.000,2394.000"/>
        <lane id="road_1_4_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="816.000,2398.000 1584.000,2398.000"/>
    </edge>
    <edge id="road_1_4_1" from="intersection_1_4" to="intersection_1_5" priority="-1">
        <lane id="road_1_4_1_0" index="0" speed="11.111" length="584.000" width="4.000" shape="810.000,2416.000 810.000,3000.000"/>
        <lane id="road_1_4_1_1" index="1" speed="11.111" length="584.000" width="4.000" shape="806.000,2416.000 806.000,3000.000"/>
        <lane id="road_1_4_1_2" index="2" speed="11.111" length="584.000" width="4.000" shape="802.000,2416.000 802.000,3000.000"/>
    </edge>
    <edge id="road_1_4_2" from="intersection_1_4" to="intersection_0_4" priority="-1">
        <lane id="road_1_4_2_0" index="0" speed="11.111" length="784.000" width="4.000" shape="784.000,2410.000 0.000,2410.000"/>
        <lane id="road_1_4_2_1" index="1" speed="11.111" length="784.000" width="4.000" shape="784.000,2406.000 0.000,2406.000"/>
        <lane id="road_1_4_2_2" index="2" speed="11.111" length="784.000" width="4.000" shape="784.000,2402.000 0.000,2402.000"/>
    </edge>
    <edge id="road_1_4_3" from="intersection_1_4" to="intersection_1_3" priority="-1">
        <lane id="road_1_4_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="790.000,2384.000 790.000,1816.000"/>
        <lane id="road_1_4_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="794.000,2384.000 794.000,1816.000"/>
        <lane id="road_1_4_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="798.000,2384.000 798.000,1816.000"/>
    </edge>
    <edge id="road_1_5_3" from="intersection_1_5" to="intersection_1_4" priority="-1">
        <lane id="road_1_5_3_0" index="0" speed="11.111" length="584.000" width="4.000" shape="790.000,3000.000 790.000,2416.000"/>
        <lane id="road_1_5_3_1" index="1" speed="11.111" length="584.000" width="4.000" shape="794.000,3000.000 794.000,2416.000"/>
        <lane id="road_1_5_3_2" index="2" speed="11.111" length="584.000" width="4.000" shape="798.000,3000.000 798.000,2416.000"/>
    </edge>
    <edge id="road_2_0_1" from="intersection_2_0" to="intersection_2_1" priority="-1">
        <lane id="road_2_0_1_0" index="0" speed="11.111" length="584.000" width="4.000" shape="1610.000,0.000 1610.000,584.000"/>
        <lane id="road_2_0_1_1" index="1" speed="11.111" length="584.000" width="4.000" shape="1606.000,0.000 1606.000,584.000"/>
        <lane id="road_2_0_1_2" index="2" speed="11.111" length="584.000" width="4.000" shape="1602.000,0.000 1602.000,584.000"/>
    </edge>
    <edge id="road_2_1_0" from="intersection_2_1" to="intersection_3_1" priority="-1">
        <lane id="road_2_1_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="1616.000,590.000 2384.000,590.000"/>
        <lane id="road_2_1_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="1616.000,594.000 2384.000,594.000"/>
        <lane id="road_2_1_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="1616.000,598.000 2384.000,598.000"/>
    </edge>
    <edge id="road_2_1_1" from="intersection_2_1" to="intersection_2_2" priority="-1">
        <lane id="road_2_1_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="1610.000,616.000 1610.000,1184.000"/>
        <lane id="road_2_1_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="1606.000,616.000 1606.000,1184.000"/>
        <lane id="road_2_1_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="1602.000,616.000 1602.000,1184.000"/>
    </edge>
    <edge id="road_2_1_2" from="intersection_2_1" to="intersection_1_1" priority="-1">
        <lane id="road_2_1_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="1584.000,610.000 816.000,610.000"/>
        <lane id="road_2_1_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="1584.000,606.000 816.000,606.000"/>
        <lane id="road_2_1_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="1584.000,602.000 816.000,602.000"/>
    </edge>
    <edge id="road_2_1_3" from="intersection_2_1" to="intersection_2_0" priority="-1">
        <lane id="road_2_1_3_0" index="0" speed="11.111" length="584.000" width="4.000" shape="1590.000,584.000 1590.000,0.000"/>
        <lane id="road_2_1_3_1" index="1" speed="11.111" length="584.000" width="4.000" shape="1594.000,584.000 1594.000,0.000"/>
        <lane id="road_2_1_3_2" index="2" speed="11.111" length="584.000" width="4.000" shape="1598.000,584.000 1598.000,0.000"/>
    </edge>
    <edge id="road_2_2_0" from="intersection_2_2" to="intersection_3_2" priority="-1">
        <lane id="road_2_2_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="1616.000,1190.000 2384.000,1190.000"/>
        <lane id="road_2_2_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="1616.000,1194.000 2384.000,1194.000"/>
        <lane id="road_2_2_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="1616.000,1198.000 2384.000,1198.000"/>
    </edge>
    <edge id="road_2_2_1" from="intersection_2_2" to="intersection_2_3" priority="-1">
        <lane id="road_2_2_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="1610.000,1216.000 1610.000,1784.000"/>
        <lane id="road_2_2_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="1606.000,1216.000 1606.000,1784.000"/>
        <lane id="road_2_2_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="1602.000,1216.000 1602.000,1784.000"/>
    </edge>
    <edge id="road_2_2_2" from="intersection_2_2" to="intersection_1_2" priority="-1">
        <lane id="road_2_2_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="1584.000,1210.000 816.000,1210.000"/>
        <lane id="road_2_2_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="1584.000,1206.000 816.000,1206.000"/>
        <lane id="road_2_2_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="1584.000,1202.000 816.000,1202.000"/>
    </edge>
    <edge id="road_2_2_3" from="intersection_2_2" to="intersection_2_1" priority="-1">
        <lane id="road_2_2_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="1590.000,1184.000 1590.000,616.000"/>
        <lane id="road_2_2_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="1594.000,1184.000 1594.000,616.000"/>
        <lane id="road_2_2_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="1598.000,1184.000 1598.000,616.000"/>
    </edge>
    <edge id="road_2_3_0" from="intersection_2_3" to="intersection_3_3" priority="-1">
        <lane id="road_2_3_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="1616.000,1790.000 2384.000,1790.000"/>
        <lane id="road_2_3_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="1616.000,1794.000 2384.000,1794.000"/>
        <lane id="road_2_3_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="1616.000,1798.000 2384.000,1798.000"/>
    </edge>
    <edge id="road_2_3_1" from="intersection_2_3" to="intersection_2_4" priority="-1">
        <lane id="road_2_3_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="1610.000,1816.000 1610.000,2384.000"/>
        <lane id="road_2_3_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="1606.000,1816.000 1606.000,2384.000"/>
        <lane id="road_2_3_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="1602.000,1816.000 1602.000,2384.000"/>
    </edge>
    <edge id="road_2_3_2" from="intersection_2_3" to="intersection_1_3" priority="-1">
        <lane id="road_2_3_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="1584.000,1810.000 816.000,1810.000"/>
        <lane id="road_2_3_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="1584.000,1806.000 816.000,1806.000"/>
        <lane id="road_2_3_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="1584.000,1802.000 816.000,1802.000"/>
    </edge>
    <edge id="road_2_3_3" from="intersection_2_3" to="intersection_2_2" priority="-1">
        <lane id="road_2_3_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="1590.000,1784.000 1590.000,1216.000"/>
        <lane id="road_2_3_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="1594.000,1784.000 1594.000,1216.000"/>
        <lane id="road_2_3_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="1598.000,1784.000 1598.000,1216.000"/>
    </edge>
    <edge id="road_2_4_0" from="intersection_2_4" to="intersection_3_4" priority="-1">
        <lane id="road_2_4_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="1616.000,2390.000 2384.000,2390.000"/>
        <lane id="road_2_4_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="1616.000,2394.000 2384.000,2394.000"/>
        <lane id="road_2_4_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="1616.000,2398.000 2384.000,2398.000"/>
    </edge>
    <edge id="road_2_4_1" from="intersection_2_4" to="intersection_2_5" priority="-1">
        <lane id="road_2_4_1_0" index="0" speed="11.111" length="584.000" width="4.000" shape="1610.000,2416.000 1610.000,3000.000"/>
        <lane id="road_2_4_1_1" index="1" speed="11.111" length="584.000" width="4.000" shape="1606.000,2416.000 1606.000,3000.000"/>
        <lane id="road_2_4_1_2" index="2" speed="11.111" length="584.000" width="4.000" shape="1602.000,2416.000 1602.000,3000.000"/>
    </edge>
    <edge id="road_2_4_2" from="intersection_2_4" to="intersection_1_4" priority="-1">
        <lane id="road_2_4_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="1584.000,2410.000 816.000,2410.000"/>
        <lane id="road_2_4_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="1584.000,2406.000 816.000,2406.000"/>
        <lane id="road_2_4_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="1584.000,2402.000 816.000,2402.000"/>
    </edge>
    <edge id="road_2_4_3" from="intersection_2_4" to="intersection_2_3" priority="-1">
        <lane id="road_2_4_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="1590.000,2384.000 1590.000,1816.000"/>
        <lane id="road_2_4_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="1594.000,2384.000 1594.000,1816.000"/>
        <lane id="road_2_4_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="1598.000,2384.000 1598.000,1816.000"/>
    </edge>
    <edge id="road_2_5_3" from="intersection_2_5" to="intersection_2_4" priority="-1">
        <lane id="road_2_5_3_0" index="0" speed="11.111" length="584.000" width="4.000" shape="1590.000,3000.000 1590.000,2416.000"/>
        <lane id="road_2_5_3_1" index="1" speed="11.111" length="584.000" width="4.000" shape="1594.000,3000.000 1594.000,2416.000"/>
        <lane id="road_2_5_3_2" index="2" speed="11.111" length="584.000" width="4.000" shape="1598.000,3000.000 1598.000,2416.000"/>
    </edge>
    <edge id="road_3_0_1" from="intersection_3_0" to="intersection_3_1" priority="-1">
        <lane id="road_3_0_1_0" index="0" speed="11.111" length="584.000" width="4.000" shape="2410.000,0.000 2410.000,584.000"/>
        <lane id="road_3_0_1_1" index="1" speed="11.111" length="584.000" width="4.000" shape="2406.000,0.000 2406.000,584.000"/>
        <lane id="road_3_0_1_2" index="2" speed="11.111" length="584.000" width="4.000" shape="2402.000,0.000 2402.000,584.000"/>
    </edge>
    <edge id="road_3_1_0" from="intersection_3_1" to="intersection_4_1" priority="-1">
        <lane id="road_3_1_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="2416.000,590.000 3184.000,590.000"/>
        <lane id="road_3_1_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="2416.000,594.000 3184.000,594.000"/>
        <lane id="road_3_1_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="2416.000,598.000 3184.000,598.000"/>
    </edge>
    <edge id="road_3_1_1" from="intersection_3_1" to="intersection_3_2" priority="-1">
        <lane id="road_3_1_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="2410.000,616.000 2410.000,1184.000"/>
        <lane id="road_3_1_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="2406.000,616.000 2406.000,1184.000"/>
        <lane id="road_3_1_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="2402.000,616.000 2402.000,1184.000"/>
    </edge>
    <edge id="road_3_1_2" from="intersection_3_1" to="intersection_2_1" priority="-1">
        <lane id="road_3_1_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="2384.000,610.000 1616.000,610.000"/>
        <lane id="road_3_1_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="2384.000,606.000 1616.000,606.000"/>
        <lane id="road_3_1_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="2384.000,602.000 1616.000,602.000"/>
    </edge>
    <edge id="road_3_1_3" from="intersection_3_1" to="intersection_3_0" priority="-1">
        <lane id="road_3_1_3_0" index="0" speed="11.111" length="584.000" width="4.000" shape="2390.000,584.000 2390.000,0.000"/>
        <lane id="road_3_1_3_1" index="1" speed="11.111" length="584.000" width="4.000" shape="2394.000,584.000 2394.000,0.000"/>
        <lane id="road_3_1_3_2" index="2" speed="11.111" length="584.000" width="4.000" shape="2398.000,584.000 2398.000,0.000"/>
    </edge>
    <edge id="road_3_2_0" from="intersection_3_2" to="intersection_4_2" priority="-1">
        <lane id="road_3_2_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="2416.000,1190.000 3184.000,1190.000"/>
        <lane id="road_3_2_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="2416.000,1194.000 3184.000,1194.000"/>
        <lane id="road_3_2_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="2416.000,1198.000 3184.000,1198.000"/>
    </edge>
    <edge id="road_3_2_1" from="intersection_3_2" to="intersection_3_3" priority="-1">
        <lane id="road_3_2_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="2410.000,1216.000 2410.000,1784.000"/>
        <lane id="road_3_2_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="2406.000,1216.000 2406.000,1784.000"/>
        <lane id="road_3_2_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="2402.000,1216.000 2402.000,1784.000"/>
    </edge>
    <edge id="road_3_2_2" from="intersection_3_2" to="intersection_2_2" priority="-1">
        <lane id="road_3_2_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="2384.000,1210.000 1616.000,1210.000"/>
        <lane id="road_3_2_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="2384.000,1206.000 1616.000,1206.000"/>
        <lane id="road_3_2_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="2384.000,1202.000 1616.000,1202.000"/>
    </edge>
    <edge id="road_3_2_3" from="intersection_3_2" to="intersection_3_1" priority="-1">
        <lane id="road_3_2_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="2390.000,1184.000 2390.000,616.000"/>
        <lane id="road_3_2_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="2394.000,1184.000 2394.000,616.000"/>
        <lane id="road_3_2_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="2398.000,1184.000 2398.000,616.000"/>
    </edge>
    <edge id="road_3_3_0" from="intersection_3_3" to="intersection_4_3" priority="-1">
        <lane id="road_3_3_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="2416.000,1790.000 3184.000,1790.000"/>
        <lane id="road_3_3_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="2416.000,1794.000 3184.000,1794.000"/>
        <lane id="road_3_3_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="2416.000,1798.000 3184.000,1798.000"/>
    </edge>
    <edge id="road_3_3_1" from="intersection_3_3" to="intersection_3_4" priority="-1">
        <lane id="road_3_3_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="2410.000,1816.000 2410.000,2384.000"/>
        <lane id="road_3_3_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="2406.000,1816.000 2406.000,2384.000"/>
        <lane id="road_3_3_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="2402.000,1816.000 2402.000,2384.000"/>
    </edge>
    <edge id="road_3_3_2" from="intersection_3_3" to="intersection_2_3" priority="-1">
        <lane id="road_3_3_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="2384.000,1810.000 1616.000,1810.000"/>
        <lane id="road_3_3_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="2384.000,1806.000 1616.000,1806.000"/>
        <lane id="road_3_3_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="2384.000,1802.000 1616.000,1802.000"/>
    </edge>
    <edge id="road_3_3_3" from="intersection_3_3" to="intersection_3_2" priority="-1">
        <lane id="road_3_3_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="2390.000,1784.000 2390.000,1216.000"/>
        <lane id="road_3_3_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="2394.000,1784.000 2394.000,1216.000"/>
        <lane id="road_3_3_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="2398.000,1784.000 2398.000,1216.000"/>
    </edge>
    <edge id="road_3_4_0" from="intersection_3_4" to="intersection_4_4" priority="-1">
        <lane id="road_3_4_0_0" index="0" speed="11.111" length="768.000" width="4.000" shape="2416.000,2390.000 3184.000,2390.000"/>
        <lane id="road_3_4_0_1" index="1" speed="11.111" length="768.000" width="4.000" shape="2416.000,2394.000 3184.000,2394.000"/>
        <lane id="road_3_4_0_2" index="2" speed="11.111" length="768.000" width="4.000" shape="2416.000,2398.000 3184.000,2398.000"/>
    </edge>
    <edge id="road_3_4_1" from="intersection_3_4" to="intersection_3_5" priority="-1">
        <lane id="road_3_4_1_0" index="0" speed="11.111" length="584.000" width="4.000" shape="2410.000,2416.000 2410.000,3000.000"/>
        <lane id="road_3_4_1_1" index="1" speed="11.111" length="584.000" width="4.000" shape="2406.000,2416.000 2406.000,3000.000"/>
        <lane id="road_3_4_1_2" index="2" speed="11.111" length="584.000" width="4.000" shape="2402.000,2416.000 2402.000,3000.000"/>
    </edge>
    <edge id="road_3_4_2" from="intersection_3_4" to="intersection_2_4" priority="-1">
        <lane id="road_3_4_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="2384.000,2410.000 1616.000,2410.000"/>
        <lane id="road_3_4_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="2384.000,2406.000 1616.000,2406.000"/>
        <lane id="road_3_4_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="2384.000,2402.000 1616.000,2402.000"/>
    </edge>
    <edge id="road_3_4_3" from="intersection_3_4" to="intersection_3_3" priority="-1">
        <lane id="road_3_4_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="2390.000,2384.000 2390.000,1816.000"/>
        <lane id="road_3_4_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="2394.000,2384.000 2394.000,1816.000"/>
        <lane id="road_3_4_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="2398.000,2384.000 2398.000,1816.000"/>
    </edge>
    <edge id="road_3_5_3" from="intersection_3_5" to="intersection_3_4" priority="-1">
        <lane id="road_3_5_3_0" index="0" speed="11.111" length="584.000" width="4.000" shape="2390.000,3000.000 2390.000,2416.000"/>
        <lane id="road_3_5_3_1" index="1" speed="11.111" length="584.000" width="4.000" shape="2394.000,3000.000 2394.000,2416.000"/>
        <lane id="road_3_5_3_2" index="2" speed="11.111" length="584.000" width="4.000" shape="2398.000,3000.000 2398.000,2416.000"/>
    </edge>
    <edge id="road_4_0_1" from="intersection_4_0" to="intersection_4_1" priority="-1">
        <lane id="road_4_0_1_0" index="0" speed="11.111" length="584.000" width="4.000" shape="3210.000,0.000 3210.000,584.000"/>
        <lane id="road_4_0_1_1" index="1" speed="11.111" length="584.000" width="4.000" shape="3206.000,0.000 3206.000,584.000"/>
        <lane id="road_4_0_1_2" index="2" speed="11.111" length="584.000" width="4.000" shape="3202.000,0.000 3202.000,584.000"/>
    </edge>
    <edge id="road_4_1_0" from="intersection_4_1" to="intersection_5_1" priority="-1">
        <lane id="road_4_1_0_0" index="0" speed="11.111" length="784.000" width="4.000" shape="3216.000,590.000 4000.000,590.000"/>
        <lane id="road_4_1_0_1" index="1" speed="11.111" length="784.000" width="4.000" shape="3216.000,594.000 4000.000,594.000"/>
        <lane id="road_4_1_0_2" index="2" speed="11.111" length="784.000" width="4.000" shape="3216.000,598.000 4000.000,598.000"/>
    </edge>
    <edge id="road_4_1_1" from="intersection_4_1" to="intersection_4_2" priority="-1">
        <lane id="road_4_1_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="3210.000,616.000 3210.000,1184.000"/>
        <lane id="road_4_1_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="3206.000,616.000 3206.000,1184.000"/>
        <lane id="road_4_1_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="3202.000,616.000 3202.000,1184.000"/>
    </edge>
    <edge id="road_4_1_2" from="intersection_4_1" to="intersection_3_1" priority="-1">
        <lane id="road_4_1_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="3184.000,610.000 2416.000,610.000"/>
        <lane id="road_4_1_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="3184.000,606.000 2416.000,606.000"/>
        <lane id="road_4_1_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="3184.000,602.000 2416.000,602.000"/>
    </edge>
    <edge id="road_4_1_3" from="intersection_4_1" to="intersection_4_0" priority="-1">
        <lane id="road_4_1_3_0" index="0" speed="11.111" length="584.000" width="4.000" shape="3190.000,584.000 3190.000,0.000"/>
        <lane id="road_4_1_3_1" index="1" speed="11.111" length="584.000" width="4.000" shape="3194.000,584.000 3194.000,0.000"/>
        <lane id="road_4_1_3_2" index="2" speed="11.111" length="584.000" width="4.000" shape="3198.000,584.000 3198.000,0.000"/>
    </edge>
    <edge id="road_4_2_0" from="intersection_4_2" to="intersection_5_2" priority="-1">
        <lane id="road_4_2_0_0" index="0" speed="11.111" length="784.000" width="4.000" shape="3216.000,1190.000 4000.000,1190.000"/>
        <lane id="road_4_2_0_1" index="1" speed="11.111" length="784.000" width="4.000" shape="3216.000,1194.000 4000.000,1194.000"/>
        <lane id="road_4_2_0_2" index="2" speed="11.111" length="784.000" width="4.000" shape="3216.000,1198.000 4000.000,1198.000"/>
    </edge>
    <edge id="road_4_2_1" from="intersection_4_2" to="intersection_4_3" priority="-1">
        <lane id="road_4_2_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="3210.000,1216.000 3210.000,1784.000"/>
        <lane id="road_4_2_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="3206.000,1216.000 3206.000,1784.000"/>
        <lane id="road_4_2_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="3202.000,1216.000 3202.000,1784.000"/>
    </edge>
    <edge id="road_4_2_2" from="intersection_4_2" to="intersection_3_2" priority="-1">
        <lane id="road_4_2_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="3184.000,1210.000 2416.000,1210.000"/>
        <lane id="road_4_2_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="3184.000,1206.000 2416.000,1206.000"/>
        <lane id="road_4_2_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="3184.000,1202.000 2416.000,1202.000"/>
    </edge>
    <edge id="road_4_2_3" from="intersection_4_2" to="intersection_4_1" priority="-1">
        <lane id="road_4_2_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="3190.000,1184.000 3190.000,616.000"/>
        <lane id="road_4_2_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="3194.000,1184.000 3194.000,616.000"/>
        <lane id="road_4_2_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="3198.000,1184.000 3198.000,616.000"/>
    </edge>
    <edge id="road_4_3_0" from="intersection_4_3" to="intersection_5_3" priority="-1">
        <lane id="road_4_3_0_0" index="0" speed="11.111" length="784.000" width="4.000" shape="3216.000,1790.000 4000.000,1790.000"/>
        <lane id="road_4_3_0_1" index="1" speed="11.111" length="784.000" width="4.000" shape="3216.000,1794.000 4000.000,1794.000"/>
        <lane id="road_4_3_0_2" index="2" speed="11.111" length="784.000" width="4.000" shape="3216.000,1798.000 4000.000,1798.000"/>
    </edge>
    <edge id="road_4_3_1" from="intersection_4_3" to="intersection_4_4" priority="-1">
        <lane id="road_4_3_1_0" index="0" speed="11.111" length="568.000" width="4.000" shape="3210.000,1816.000 3210.000,2384.000"/>
        <lane id="road_4_3_1_1" index="1" speed="11.111" length="568.000" width="4.000" shape="3206.000,1816.000 3206.000,2384.000"/>
        <lane id="road_4_3_1_2" index="2" speed="11.111" length="568.000" width="4.000" shape="3202.000,1816.000 3202.000,2384.000"/>
    </edge>
    <edge id="road_4_3_2" from="intersection_4_3" to="intersection_3_3" priority="-1">
        <lane id="road_4_3_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="3184.000,1810.000 2416.000,1810.000"/>
        <lane id="road_4_3_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="3184.000,1806.000 2416.000,1806.000"/>
        <lane id="road_4_3_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="3184.000,1802.000 2416.000,1802.000"/>
    </edge>
    <edge id="road_4_3_3" from="intersection_4_3" to="intersection_4_2" priority="-1">
        <lane id="road_4_3_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="3190.000,1784.000 3190.000,1216.000"/>
        <lane id="road_4_3_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="3194.000,1784.000 3194.000,1216.000"/>
        <lane id="road_4_3_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="3198.000,1784.000 3198.000,1216.000"/>
    </edge>
    <edge id="road_4_4_0" from="intersection_4_4" to="intersection_5_4" priority="-1">
        <lane id="road_4_4_0_0" index="0" speed="11.111" length="784.000" width="4.000" shape="3216.000,2390.000 4000.000,2390.000"/>
        <lane id="road_4_4_0_1" index="1" speed="11.111" length="784.000" width="4.000" shape="3216.000,2394.000 4000.000,2394.000"/>
        <lane id="road_4_4_0_2" index="2" speed="11.111" length="784.000" width="4.000" shape="3216.000,2398.000 4000.000,2398.000"/>
    </edge>
    <edge id="road_4_4_1" from="intersection_4_4" to="intersection_4_5" priority="-1">
        <lane id="road_4_4_1_0" index="0" speed="11.111" length="584.000" width="4.000" shape="3210.000,2416.000 3210.000,3000.000"/>
        <lane id="road_4_4_1_1" index="1" speed="11.111" length="584.000" width="4.000" shape="3206.000,2416.000 3206.000,3000.000"/>
        <lane id="road_4_4_1_2" index="2" speed="11.111" length="584.000" width="4.000" shape="3202.000,2416.000 3202.000,3000.000"/>
    </edge>
    <edge id="road_4_4_2" from="intersection_4_4" to="intersection_3_4" priority="-1">
        <lane id="road_4_4_2_0" index="0" speed="11.111" length="768.000" width="4.000" shape="3184.000,2410.000 2416.000,2410.000"/>
        <lane id="road_4_4_2_1" index="1" speed="11.111" length="768.000" width="4.000" shape="3184.000,2406.000 2416.000,2406.000"/>
        <lane id="road_4_4_2_2" index="2" speed="11.111" length="768.000" width="4.000" shape="3184.000,2402.000 2416.000,2402.000"/>
    </edge>
    <edge id="road_4_4_3" from="intersection_4_4" to="intersection_4_3" priority="-1">
        <lane id="road_4_4_3_0" index="0" speed="11.111" length="568.000" width="4.000" shape="3190.000,2384.000 3190.000,1816.000"/>
        <lane id="road_4_4_3_1" index="1" speed="11.111" length="568.000" width="4.000" shape="3194.000,2384.000 3194.000,1816.000"/>
        <lane id="road_4_4_3_2" index="2" speed="11.111" length="568.000" width="4.000" shape="3198.000,2384.000 3198.000,1816.000"/>
    </edge>
    <edge id="road_4_5_3" from="intersection_4_5" to="intersection_4_4" priority="-1">
        <lane id="road_4_5_3_0" index="0" speed="11.111" length="584.000" width="4.000" shape="3190.000,3000.000 3190.000,2416.000"/>
        <lane id="road_4_5_3_1" index="1" speed="11.111" length="584.000" width="4.000" shape="3194.000,3000.000 3194.000,2416.000"/>
        <lane id="road_4_5_3_2" index="2" speed="11.111" length="584.000" width="4.000" shape="3198.000,3000.000 3198.000,2416.000"/>
    </edge>
    <edge id="road_5_1_2" from="intersection_5_1" to="intersection_4_1" priority="-1">
        <lane id="road_5_1_2_0" index="0" speed="11.111" length="784.000" width="4.000" shape="4000.000,610.000 3216.000,610.000"/>
        <lane id="road_5_1_2_1" index="1" speed="11.111" length="784.000" width="4.000" shape="4000.000,606.000 3216.000,606.000"/>
        <lane id="road_5_1_2_2" index="2" speed="11.111" length="784.000" width="4.000" shape="4000.000,602.000 3216.000,602.000"/>
    </edge>
    <edge id="road_5_2_2" from="intersection_5_2" to="intersection_4_2" priority="-1">
        <lane id="road_5_2_2_0" index="0" speed="11.111" length="784.000" width="4.000" shape="4000.000,1210.000 3216.000,1210.000"/>
        <lane id="road_5_2_2_1" index="1" speed="11.111" length="784.000" width="4.000" shape="4000.000,1206.000 3216.000,1206.000"/>
        <lane id="road_5_2_2_2" index="2" speed="11.111" length="784.000" width="4.000" shape="4000.000,1202.000 3216.000,1202.000"/>
    </edge>
    <edge id="road_5_3_2" from="intersection_5_3" to="intersection_4_3" priority="-1">
        <lane id="road_5_3_2_0" index="0" speed="11.111" length="784.000" width="4.000" shape="4000.000,1810.000 3216.000,1810.000"/>
        <lane id="road_5_3_2_1" index="1" speed="11.111" length="784.000" width="4.000" shape="4000.000,1806.000 3216.000,1806.000"/>
        <lane id="road_5_3_2_2" index="2" speed="11.111" length="784.000" width="4.000" shape="4000.000,1802.000 3216.000,1802.000"/>
    </edge>
    <edge id="road_5_4_2" from="intersection_5_4" to="intersection_4_4" priority="-1">
        <lane id="road_5_4_2_0" index="0" speed="11.111" length="784.000" width="4.000" shape="4000.000,2410.000 3216.000,2410.000"/>
        <lane id="road_5_4_2_1" index="1" speed="11.111" length="784.000" width="4.000" shape="4000.000,2406.000 3216.000,2406.000"/>
        <lane id="road_5_4_2_2" index="2" speed="11.111" length="784.000" width="4.000" shape="4000.000,2402.000 3216.000,2402.000"/>
    </edge>

    <tlLogic id="intersection_1_1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_1_2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_1_3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_1_4" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_2_1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_2_2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_2_3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_2_4" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_3_1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_3_2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_3_3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_3_4" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_4_1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_4_2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_4_3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="intersection_4_4" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgGrrGGgGrr"/>
        <phase duration="3"  state="yygyrryygyrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="GrrGGgGrrGGg"/>
        <phase duration="3"  state="yrryygyrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>

    <junction id="intersection_0_1" type="dead_end" x="0.000" y="600.000" incLanes="road_1_1_2_0 road_1_1_2_1 road_1_1_2_2" intLanes="" shape="0.000,600.000 0.000,612.000 0.000,600.000"/>
    <junction id="intersection_0_2" type="dead_end" x="0.000" y="1200.000" incLanes="road_1_2_2_0 road_1_2_2_1 road_1_2_2_2" intLanes="" shape="0.000,1200.000 0.000,1212.000 0.000,1200.000"/>
    <junction id="intersection_0_3" type="dead_end" x="0.000" y="1800.000" incLanes="road_1_3_2_0 road_1_3_2_1 road_1_3_2_2" intLanes="" shape="0.000,1800.000 0.000,1812.000 0.000,1800.000"/>
    <junction id="intersection_0_4" type="dead_end" x="0.000" y="2400.000" incLanes="road_1_4_2_0 road_1_4_2_1 road_1_4_2_2" intLanes="" shape="0.000,2400.000 0.000,2412.000 0.000,2400.000"/>
    <junction id="intersection_1_0" type="dead_end" x="800.000" y="0.000" incLanes="road_1_1_3_0 road_1_1_3_1 road_1_1_3_2" intLanes="" shape="800.000,0.000 788.000,0.000 800.000,0.000"/>
    <junction id="intersection_1_1" type="traffic_light" x="800.000" y="600.000" incLanes="road_1_2_3_0 road_1_2_3_1 road_1_2_3_2 road_2_1_2_0 road_2_1_2_1 road_2_1_2_2 road_1_0_1_0 road_1_0_1_1 road_1_0_1_2 road_0_1_0_0 road_0_1_0_1 road_0_1_0_2" intLanes=":intersection_1_1_0_0 :intersection_1_1_1_0 :intersection_1_1_12_0 :intersection_1_1_3_0 :intersection_1_1_4_0 :intersection_1_1_13_0 :intersection_1_1_6_0 :intersection_1_1_7_0 :intersection_1_1_14_0 :intersection_1_1_9_0 :intersection_1_1_10_0 :intersection_1_1_15_0" shape="788.000,616.000 812.000,616.000 812.444,613.778 813.000,613.000 813.778,612.444 814.778,612.111 816.000,612.000 816.000,588.000 813.778,587.556 813.000,587.000 812.444,586.222 812.111,585.222 812.000,584.000 788.000,584.000 787.556,586.222 787.000,587.000 786.222,587.556 785.222,587.889 784.000,588.000 784.000,612.000 786.222,612.444 787.000,613.000 787.556,613.778 787.889,614.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_1_2" type="traffic_light" x="800.000" y="1200.000" incLanes="road_1_3_3_0 road_1_3_3_1 road_1_3_3_2 road_2_2_2_0 road_2_2_2_1 road_2_2_2_2 road_1_1_1_0 road_1_1_1_1 road_1_1_1_2 road_0_2_0_0 road_0_2_0_1 road_0_2_0_2" intLanes=":intersection_1_2_0_0 :intersection_1_2_1_0 :intersection_1_2_12_0 :intersection_1_2_3_0 :intersection_1_2_4_0 :intersection_1_2_13_0 :intersection_1_2_6_0 :intersection_1_2_7_0 :intersection_1_2_14_0 :intersection_1_2_9_0 :intersection_1_2_10_0 :intersection_1_2_15_0" shape="788.000,1216.000 812.000,1216.000 812.444,1213.778 813.000,1213.000 813.778,1212.444 814.778,1212.111 816.000,1212.000 816.000,1188.000 813.778,1187.556 813.000,1187.000 812.444,1186.222 812.111,1185.222 812.000,1184.000 788.000,1184.000 787.556,1186.222 787.000,1187.000 786.222,1187.556 785.222,1187.889 784.000,1188.000 784.000,1212.000 786.222,1212.444 787.000,1213.000 787.556,1213.778 787.889,1214.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_1_3" type="traffic_light" x="800.000" y="1800.000" incLanes="road_1_4_3_0 road_1_4_3_1 road_1_4_3_2 road_2_3_2_0 road_2_3_2_1 road_2_3_2_2 road_1_2_1_0 road_1_2_1_1 road_1_2_1_2 road_0_3_0_0 road_0_3_0_1 road_0_3_0_2" intLanes=":intersection_1_3_0_0 :intersection_1_3_1_0 :intersection_1_3_12_0 :intersection_1_3_3_0 :intersection_1_3_4_0 :intersection_1_3_13_0 :intersection_1_3_6_0 :intersection_1_3_7_0 :intersection_1_3_14_0 :intersection_1_3_9_0 :intersection_1_3_10_0 :intersection_1_3_15_0" shape="788.000,1816.000 812.000,1816.000 812.444,1813.778 813.000,1813.000 813.778,1812.444 814.778,1812.111 816.000,1812.000 816.000,1788.000 813.778,1787.556 813.000,1787.000 812.444,1786.222 812.111,1785.222 812.000,1784.000 788.000,1784.000 787.556,1786.222 787.000,1787.000 786.222,1787.556 785.222,1787.889 784.000,1788.000 784.000,1812.000 786.222,1812.444 787.000,1813.000 787.556,1813.778 787.889,1814.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_1_4" type="traffic_light" x="800.000" y="2400.000" incLanes="road_1_5_3_0 road_1_5_3_1 road_1_5_3_2 road_2_4_2_0 road_2_4_2_1 road_2_4_2_2 road_1_3_1_0 road_1_3_1_1 road_1_3_1_2 road_0_4_0_0 road_0_4_0_1 road_0_4_0_2" intLanes=":intersection_1_4_0_0 :intersection_1_4_1_0 :intersection_1_4_12_0 :intersection_1_4_3_0 :intersection_1_4_4_0 :intersection_1_4_13_0 :intersection_1_4_6_0 :intersection_1_4_7_0 :intersection_1_4_14_0 :intersection_1_4_9_0 :intersection_1_4_10_0 :intersection_1_4_15_0" shape="788.000,2416.000 812.000,2416.000 812.444,2413.778 813.000,2413.000 813.778,2412.444 814.778,2412.111 816.000,2412.000 816.000,2388.000 813.778,2387.556 813.000,2387.000 812.444,2386.222 812.111,2385.222 812.000,2384.000 788.000,2384.000 787.556,2386.222 787.000,2387.000 786.222,2387.556 785.222,2387.889 784.000,2388.000 784.000,2412.000 786.222,2412.444 787.000,2413.000 787.556,2413.778 787.889,2414.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_1_5" type="dead_end" x="800.000" y="3000.000" incLanes="road_1_4_1_0 road_1_4_1_1 road_1_4_1_2" intLanes="" shape="800.000,3000.000 812.000,3000.000 800.000,3000.000"/>
    <junction id="intersection_2_0" type="dead_end" x="1600.000" y="0.000" incLanes="road_2_1_3_0 road_2_1_3_1 road_2_1_3_2" intLanes="" shape="1600.000,0.000 1588.000,0.000 1600.000,0.000"/>
    <junction id="intersection_2_1" type="traffic_light" x="1600.000" y="600.000" incLanes="road_2_2_3_0 road_2_2_3_1 road_2_2_3_2 road_3_1_2_0 road_3_1_2_1 road_3_1_2_2 road_2_0_1_0 road_2_0_1_1 road_2_0_1_2 road_1_1_0_0 road_1_1_0_1 road_1_1_0_2" intLanes=":intersection_2_1_0_0 :intersection_2_1_1_0 :intersection_2_1_12_0 :intersection_2_1_3_0 :intersection_2_1_4_0 :intersection_2_1_13_0 :intersection_2_1_6_0 :intersection_2_1_7_0 :intersection_2_1_14_0 :intersection_2_1_9_0 :intersection_2_1_10_0 :intersection_2_1_15_0" shape="1588.000,616.000 1612.000,616.000 1612.444,613.778 1613.000,613.000 1613.778,612.444 1614.778,612.111 1616.000,612.000 1616.000,588.000 1613.778,587.556 1613.000,587.000 1612.444,586.222 1612.111,585.222 1612.000,584.000 1588.000,584.000 1587.556,586.222 1587.000,587.000 1586.222,587.556 1585.222,587.889 1584.000,588.000 1584.000,612.000 1586.222,612.444 1587.000,613.000 1587.556,613.778 1587.889,614.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_2_2" type="traffic_light" x="1600.000" y="1200.000" incLanes="road_2_3_3_0 road_2_3_3_1 road_2_3_3_2 road_3_2_2_0 road_3_2_2_1 road_3_2_2_2 road_2_1_1_0 road_2_1_1_1 road_2_1_1_2 road_1_2_0_0 road_1_2_0_1 road_1_2_0_2" intLanes=":intersection_2_2_0_0 :intersection_2_2_1_0 :intersection_2_2_12_0 :intersection_2_2_3_0 :intersection_2_2_4_0 :intersection_2_2_13_0 :intersection_2_2_6_0 :intersection_2_2_7_0 :intersection_2_2_14_0 :intersection_2_2_9_0 :intersection_2_2_10_0 :intersection_2_2_15_0" shape="1588.000,1216.000 1612.000,1216.000 1612.444,1213.778 1613.000,1213.000 1613.778,1212.444 1614.778,1212.111 1616.000,1212.000 1616.000,1188.000 1613.778,1187.556 1613.000,1187.000 1612.444,1186.222 1612.111,1185.222 1612.000,1184.000 1588.000,1184.000 1587.556,1186.222 1587.000,1187.000 1586.222,1187.556 1585.222,1187.889 1584.000,1188.000 1584.000,1212.000 1586.222,1212.444 1587.000,1213.000 1587.556,1213.778 1587.889,1214.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_2_3" type="traffic_light" x="1600.000" y="1800.000" incLanes="road_2_4_3_0 road_2_4_3_1 road_2_4_3_2 road_3_3_2_0 road_3_3_2_1 road_3_3_2_2 road_2_2_1_0 road_2_2_1_1 road_2_2_1_2 road_1_3_0_0 road_1_3_0_1 road_1_3_0_2" intLanes=":intersection_2_3_0_0 :intersection_2_3_1_0 :intersection_2_3_12_0 :intersection_2_3_3_0 :intersection_2_3_4_0 :intersection_2_3_13_0 :intersection_2_3_6_0 :intersection_2_3_7_0 :intersection_2_3_14_0 :intersection_2_3_9_0 :intersection_2_3_10_0 :intersection_2_3_15_0" shape="1588.000,1816.000 1612.000,1816.000 1612.444,1813.778 1613.000,1813.000 1613.778,1812.444 1614.778,1812.111 1616.000,1812.000 1616.000,1788.000 1613.778,1787.556 1613.000,1787.000 1612.444,1786.222 1612.111,1785.222 1612.000,1784.000 1588.000,1784.000 1587.556,1786.222 1587.000,1787.000 1586.222,1787.556 1585.222,1787.889 1584.000,1788.000 1584.000,1812.000 1586.222,1812.444 1587.000,1813.000 1587.556,1813.778 1587.889,1814.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_2_4" type="traffic_light" x="1600.000" y="2400.000" incLanes="road_2_5_3_0 road_2_5_3_1 road_2_5_3_2 road_3_4_2_0 road_3_4_2_1 road_3_4_2_2 road_2_3_1_0 road_2_3_1_1 road_2_3_1_2 road_1_4_0_0 road_1_4_0_1 road_1_4_0_2" intLanes=":intersection_2_4_0_0 :intersection_2_4_1_0 :intersection_2_4_12_0 :intersection_2_4_3_0 :intersection_2_4_4_0 :intersection_2_4_13_0 :intersection_2_4_6_0 :intersection_2_4_7_0 :intersection_2_4_14_0 :intersection_2_4_9_0 :intersection_2_4_10_0 :intersection_2_4_15_0" shape="1588.000,2416.000 1612.000,2416.000 1612.444,2413.778 1613.000,2413.000 1613.778,2412.444 1614.778,2412.111 1616.000,2412.000 1616.000,2388.000 1613.778,2387.556 1613.000,2387.000 1612.444,2386.222 1612.111,2385.222 1612.000,2384.000 1588.000,2384.000 1587.556,2386.222 1587.000,2387.000 1586.222,2387.556 1585.222,2387.889 1584.000,2388.000 1584.000,2412.000 1586.222,2412.444 1587.000,2413.000 1587.556,2413.778 1587.889,2414.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_2_5" type="dead_end" x="1600.000" y="3000.000" incLanes="road_2_4_1_0 road_2_4_1_1 road_2_4_1_2" intLanes="" shape="1600.000,3000.000 1612.000,3000.000 1600.000,3000.000"/>
    <junction id="intersection_3_0" type="dead_end" x="2400.000" y="0.000" incLanes="road_3_1_3_0 road_3_1_3_1 road_3_1_3_2" intLanes="" shape="2400.000,0.000 2388.000,0.000 2400.000,0.000"/>
    <junction id="intersection_3_1" type="traffic_light" x="2400.000" y="600.000" incLanes="road_3_2_3_0 road_3_2_3_1 road_3_2_3_2 road_4_1_2_0 road_4_1_2_1 road_4_1_2_2 road_3_0_1_0 road_3_0_1_1 road_3_0_1_2 road_2_1_0_0 road_2_1_0_1 road_2_1_0_2" intLanes=":intersection_3_1_0_0 :intersection_3_1_1_0 :intersection_3_1_12_0 :intersection_3_1_3_0 :intersection_3_1_4_0 :intersection_3_1_13_0 :intersection_3_1_6_0 :intersection_3_1_7_0 :intersection_3_1_14_0 :intersection_3_1_9_0 :intersection_3_1_10_0 :intersection_3_1_15_0" shape="2388.000,616.000 2412.000,616.000 2412.444,613.778 2413.000,613.000 2413.778,612.444 2414.778,612.111 2416.000,612.000 2416.000,588.000 2413.778,587.556 2413.000,587.000 2412.444,586.222 2412.111,585.222 2412.000,584.000 2388.000,584.000 2387.556,586.222 2387.000,587.000 2386.222,587.556 2385.222,587.889 2384.000,588.000 2384.000,612.000 2386.222,612.444 2387.000,613.000 2387.556,613.778 2387.889,614.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_3_2" type="traffic_light" x="2400.000" y="1200.000" incLanes="road_3_3_3_0 road_3_3_3_1 road_3_3_3_2 road_4_2_2_0 road_4_2_2_1 road_4_2_2_2 road_3_1_1_0 road_3_1_1_1 road_3_1_1_2 road_2_2_0_0 road_2_2_0_1 road_2_2_0_2" intLanes=":intersection_3_2_0_0 :intersection_3_2_1_0 :intersection_3_2_12_0 :intersection_3_2_3_0 :intersection_3_2_4_0 :intersection_3_2_13_0 :intersection_3_2_6_0 :intersection_3_2_7_0 :intersection_3_2_14_0 :intersection_3_2_9_0 :intersection_3_2_10_0 :intersection_3_2_15_0" shape="2388.000,1216.000 2412.000,1216.000 2412.444,1213.778 2413.000,1213.000 2413.778,1212.444 2414.778,1212.111 2416.000,1212.000 2416.000,1188.000 2413.778,1187.556 2413.000,1187.000 2412.444,1186.222 2412.111,1185.222 2412.000,1184.000 2388.000,1184.000 2387.556,1186.222 2387.000,1187.000 2386.222,1187.556 2385.222,1187.889 2384.000,1188.000 2384.000,1212.000 2386.222,1212.444 2387.000,1213.000 2387.556,1213.778 2387.889,1214.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_3_3" type="traffic_light" x="2400.000" y="1800.000" incLanes="road_3_4_3_0 road_3_4_3_1 road_3_4_3_2 road_4_3_2_0 road_4_3_2_1 road_4_3_2_2 road_3_2_1_0 road_3_2_1_1 road_3_2_1_2 road_2_3_0_0 road_2_3_0_1 road_2_3_0_2" intLanes=":intersection_3_3_0_0 :intersection_3_3_1_0 :intersection_3_3_12_0 :intersection_3_3_3_0 :intersection_3_3_4_0 :intersection_3_3_13_0 :intersection_3_3_6_0 :intersection_3_3_7_0 :intersection_3_3_14_0 :intersection_3_3_9_0 :intersection_3_3_10_0 :intersection_3_3_15_0" shape="2388.000,1816.000 2412.000,1816.000 2412.444,1813.778 2413.000,1813.000 2413.778,1812.444 2414.778,1812.111 2416.000,1812.000 2416.000,1788.000 2413.778,1787.556 2413.000,1787.000 2412.444,1786.222 2412.111,1785.222 2412.000,1784.000 2388.000,1784.000 2387.556,1786.222 2387.000,1787.000 2386.222,1787.556 2385.222,1787.889 2384.000,1788.000 2384.000,1812.000 2386.222,1812.444 2387.000,1813.000 2387.556,1813.778 2387.889,1814.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_3_4" type="traffic_light" x="2400.000" y="2400.000" incLanes="road_3_5_3_0 road_3_5_3_1 road_3_5_3_2 road_4_4_2_0 road_4_4_2_1 road_4_4_2_2 road_3_3_1_0 road_3_3_1_1 road_3_3_1_2 road_2_4_0_0 road_2_4_0_1 road_2_4_0_2" intLanes=":intersection_3_4_0_0 :intersection_3_4_1_0 :intersection_3_4_12_0 :intersection_3_4_3_0 :intersection_3_4_4_0 :intersection_3_4_13_0 :intersection_3_4_6_0 :intersection_3_4_7_0 :intersection_3_4_14_0 :intersection_3_4_9_0 :intersection_3_4_10_0 :intersection_3_4_15_0" shape="2388.000,2416.000 2412.000,2416.000 2412.444,2413.778 2413.000,2413.000 2413.778,2412.444 2414.778,2412.111 2416.000,2412.000 2416.000,2388.000 2413.778,2387.556 2413.000,2387.000 2412.444,2386.222 2412.111,2385.222 2412.000,2384.000 2388.000,2384.000 2387.556,2386.222 2387.000,2387.000 2386.222,2387.556 2385.222,2387.889 2384.000,2388.000 2384.000,2412.000 2386.222,2412.444 2387.000,2413.000 2387.556,2413.778 2387.889,2414.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_3_5" type="dead_end" x="2400.000" y="3000.000" incLanes="road_3_4_1_0 road_3_4_1_1 road_3_4_1_2" intLanes="" shape="2400.000,3000.000 2412.000,3000.000 2400.000,3000.000"/>
    <junction id="intersection_4_0" type="dead_end" x="3200.000" y="0.000" incLanes="road_4_1_3_0 road_4_1_3_1 road_4_1_3_2" intLanes="" shape="3200.000,0.000 3188.000,0.000 3200.000,0.000"/>
    <junction id="intersection_4_1" type="traffic_light" x="3200.000" y="600.000" incLanes="road_4_2_3_0 road_4_2_3_1 road_4_2_3_2 road_5_1_2_0 road_5_1_2_1 road_5_1_2_2 road_4_0_1_0 road_4_0_1_1 road_4_0_1_2 road_3_1_0_0 road_3_1_0_1 road_3_1_0_2" intLanes=":intersection_4_1_0_0 :intersection_4_1_1_0 :intersection_4_1_12_0 :intersection_4_1_3_0 :intersection_4_1_4_0 :intersection_4_1_13_0 :intersection_4_1_6_0 :intersection_4_1_7_0 :intersection_4_1_14_0 :intersection_4_1_9_0 :intersection_4_1_10_0 :intersection_4_1_15_0" shape="3188.000,616.000 3212.000,616.000 3212.444,613.778 3213.000,613.000 3213.778,612.444 3214.778,612.111 3216.000,612.000 3216.000,588.000 3213.778,587.556 3213.000,587.000 3212.444,586.222 3212.111,585.222 3212.000,584.000 3188.000,584.000 3187.556,586.222 3187.000,587.000 3186.222,587.556 3185.222,587.889 3184.000,588.000 3184.000,612.000 3186.222,612.444 3187.000,613.000 3187.556,613.778 3187.889,614.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_4_2" type="traffic_light" x="3200.000" y="1200.000" incLanes="road_4_3_3_0 road_4_3_3_1 road_4_3_3_2 road_5_2_2_0 road_5_2_2_1 road_5_2_2_2 road_4_1_1_0 road_4_1_1_1 road_4_1_1_2 road_3_2_0_0 road_3_2_0_1 road_3_2_0_2" intLanes=":intersection_4_2_0_0 :intersection_4_2_1_0 :intersection_4_2_12_0 :intersection_4_2_3_0 :intersection_4_2_4_0 :intersection_4_2_13_0 :intersection_4_2_6_0 :intersection_4_2_7_0 :intersection_4_2_14_0 :intersection_4_2_9_0 :intersection_4_2_10_0 :intersection_4_2_15_0" shape="3188.000,1216.000 3212.000,1216.000 3212.444,1213.778 3213.000,1213.000 3213.778,1212.444 3214.778,1212.111 3216.000,1212.000 3216.000,1188.000 3213.778,1187.556 3213.000,1187.000 3212.444,1186.222 3212.111,1185.222 3212.000,1184.000 3188.000,1184.000 3187.556,1186.222 3187.000,1187.000 3186.222,1187.556 3185.222,1187.889 3184.000,1188.000 3184.000,1212.000 3186.222,1212.444 3187.000,1213.000 3187.556,1213.778 3187.889,1214.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_4_3" type="traffic_light" x="3200.000" y="1800.000" incLanes="road_4_4_3_0 road_4_4_3_1 road_4_4_3_2 road_5_3_2_0 road_5_3_2_1 road_5_3_2_2 road_4_2_1_0 road_4_2_1_1 road_4_2_1_2 road_3_3_0_0 road_3_3_0_1 road_3_3_0_2" intLanes=":intersection_4_3_0_0 :intersection_4_3_1_0 :intersection_4_3_12_0 :intersection_4_3_3_0 :intersection_4_3_4_0 :intersection_4_3_13_0 :intersection_4_3_6_0 :intersection_4_3_7_0 :intersection_4_3_14_0 :intersection_4_3_9_0 :intersection_4_3_10_0 :intersection_4_3_15_0" shape="3188.000,1816.000 3212.000,1816.000 3212.444,1813.778 3213.000,1813.000 3213.778,1812.444 3214.778,1812.111 3216.000,1812.000 3216.000,1788.000 3213.778,1787.556 3213.000,1787.000 3212.444,1786.222 3212.111,1785.222 3212.000,1784.000 3188.000,1784.000 3187.556,1786.222 3187.000,1787.000 3186.222,1787.556 3185.222,1787.889 3184.000,1788.000 3184.000,1812.000 3186.222,1812.444 3187.000,1813.000 3187.556,1813.778 3187.889,1814.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_4_4" type="traffic_light" x="3200.000" y="2400.000" incLanes="road_4_5_3_0 road_4_5_3_1 road_4_5_3_2 road_5_4_2_0 road_5_4_2_1 road_5_4_2_2 road_4_3_1_0 road_4_3_1_1 road_4_3_1_2 road_3_4_0_0 road_3_4_0_1 road_3_4_0_2" intLanes=":intersection_4_4_0_0 :intersection_4_4_1_0 :intersection_4_4_12_0 :intersection_4_4_3_0 :intersection_4_4_4_0 :intersection_4_4_13_0 :intersection_4_4_6_0 :intersection_4_4_7_0 :intersection_4_4_14_0 :intersection_4_4_9_0 :intersection_4_4_10_0 :intersection_4_4_15_0" shape="3188.000,2416.000 3212.000,2416.000 3212.444,2413.778 3213.000,2413.000 3213.778,2412.444 3214.778,2412.111 3216.000,2412.000 3216.000,2388.000 3213.778,2387.556 3213.000,2387.000 3212.444,2386.222 3212.111,2385.222 3212.000,2384.000 3188.000,2384.000 3187.556,2386.222 3187.000,2387.000 3186.222,2387.556 3185.222,2387.889 3184.000,2388.000 3184.000,2412.000 3186.222,2412.444 3187.000,2413.000 3187.556,2413.778 3187.889,2414.778">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="100000000000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010100000" foes="100010110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000010000110" foes="100010000110" cont="0"/>
        <request index="5"  response="010110000100" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000100000" foes="010000110100" cont="0"/>
        <request index="8"  response="100000100010" foes="110000100010" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000110000010" foes="000110100010" cont="0"/>
        <request index="11" response="000100010110" foes="000100010110" cont="1"/>
    </junction>
    <junction id="intersection_4_5" type="dead_end" x="3200.000" y="3000.000" incLanes="road_4_4_1_0 road_4_4_1_1 road_4_4_1_2" intLanes="" shape="3200.000,3000.000 3212.000,3000.000 3200.000,3000.000"/>
    <junction id="intersection_5_1" type="dead_end" x="4000.000" y="600.000" incLanes="road_4_1_0_0 road_4_1_0_1 road_4_1_0_2" intLanes="" shape="4000.000,600.000 4000.000,588.000 4000.000,600.000"/>
    <junction id="intersection_5_2" type="dead_end" x="4000.000" y="1200.000" incLanes="road_4_2_0_0 road_4_2_0_1 road_4_2_0_2" intLanes="" shape="4000.000,1200.000 4000.000,1188.000 4000.000,1200.000"/>
    <junction id="intersection_5_3" type="dead_end" x="4000.000" y="1800.000" incLanes="road_4_3_0_0 road_4_3_0_1 road_4_3_0_2" intLanes="" shape="4000.000,1800.000 4000.000,1788.000 4000.000,1800.000"/>
    <junction id="intersection_5_4" type="dead_end" x="4000.000" y="2400.000" incLanes="road_4_4_0_0 road_4_4_0_1 road_4_4_0_2" intLanes="" shape="4000.000,2400.000 4000.000,2388.000 4000.000,2400.000"/>

    <junction id=":intersection_1_1_12_0" type="internal" x="802.839" y="602.296" incLanes=":intersection_1_1_2_0 road_1_0_1_1" intLanes=":intersection_1_1_4_0 :intersection_1_1_5_0 :intersection_1_1_7_0 :intersection_1_1_11_0"/>
    <junction id=":intersection_1_1_13_0" type="internal" x="802.296" y="597.161" incLanes=":intersection_1_1_5_0 road_0_1_0_1" intLanes=":intersection_1_1_2_0 :intersection_1_1_7_0 :intersection_1_1_8_0 :intersection_1_1_10_0"/>
    <junction id=":intersection_1_1_14_0" type="internal" x="797.161" y="597.704" incLanes=":intersection_1_1_8_0 road_1_2_3_1" intLanes=":intersection_1_1_1_0 :intersection_1_1_5_0 :intersection_1_1_10_0 :intersection_1_1_11_0"/>
    <junction id=":intersection_1_1_15_0" type="internal" x="797.704" y="602.839" incLanes=":intersection_1_1_11_0 road_2_1_2_1" intLanes=":intersection_1_1_1_0 :intersection_1_1_2_0 :intersection_1_1_4_0 :intersection_1_1_8_0"/>
    <junction id=":intersection_1_2_12_0" type="internal" x="802.839" y="1202.296" incLanes=":intersection_1_2_2_0 road_1_1_1_1" intLanes=":intersection_1_2_4_0 :intersection_1_2_5_0 :intersection_1_2_7_0 :intersection_1_2_11_0"/>
    <junction id=":intersection_1_2_13_0" type="internal" x="802.296" y="1197.161" incLanes=":intersection_1_2_5_0 road_0_2_0_1" intLanes=":intersection_1_2_2_0 :intersection_1_2_7_0 :intersection_1_2_8_0 :intersection_1_2_10_0"/>
    <junction id=":intersection_1_2_14_0" type="internal" x="797.161" y="1197.704" incLanes=":intersection_1_2_8_0 road_1_3_3_1" intLanes=":intersection_1_2_1_0 :intersection_1_2_5_0 :intersection_1_2_10_0 :intersection_1_2_11_0"/>
    <junction id=":intersection_1_2_15_0" type="internal" x="797.704" y="1202.839" incLanes=":intersection_1_2_11_0 road_2_2_2_1" intLanes=":intersection_1_2_1_0 :intersection_1_2_2_0 :intersection_1_2_4_0 :intersection_1_2_8_0"/>
    <junction id=":intersection_1_3_12_0" type="internal" x="802.839" y="1802.296" incLanes=":intersection_1_3_2_0 road_1_2_1_1" intLanes=":intersection_1_3_4_0 :intersection_1_3_5_0 :intersection_1_3_7_0 :intersection_1_3_11_0"/>
    <junction id=":intersection_1_3_13_0" type="internal" x="802.296" y="1797.161" incLanes=":intersection_1_3_5_0 road_0_3_0_1" intLanes=":intersection_1_3_2_0 :intersection_1_3_7_0 :intersection_1_3_8_0 :intersection_1_3_10_0"/>
    <junction id=":intersection_1_3_14_0" type="internal" x="797.161" y="1797.704" incLanes=":intersection_1_3_8_0 road_1_4_3_1" intLanes=":intersection_1_3_1_0 :intersection_1_3_5_0 :intersection_1_3_10_0 :intersection_1_3_11_0"/>
    <junction id=":intersection_1_3_15_0" type="internal" x="797.704" y="1802.839" incLanes=":intersection_1_3_11_0 road_2_3_2_1" intLanes=":intersection_1_3_1_0 :intersection_1_3_2_0 :intersection_1_3_4_0 :intersection_1_3_8_0"/>
    <junction id=":intersection_1_4_12_0" type="internal" x="802.839" y="2402.296" incLanes=":intersection_1_4_2_0 road_1_3_1_1" intLanes=":intersection_1_4_4_0 :intersection_1_4_5_0 :intersection_1_4_7_0 :intersection_1_4_11_0"/>
    <junction id=":intersection_1_4_13_0" type="internal" x="802.296" y="2397.161" incLanes=":intersection_1_4_5_0 road_0_4_0_1" intLanes=":intersection_1_4_2_0 :intersection_1_4_7_0 :intersection_1_4_8_0 :intersection_1_4_10_0"/>
    <junction id=":intersection_1_4_14_0" type="internal" x="797.161" y="2397.704" incLanes=":intersection_1_4_8_0 road_1_5_3_1" intLanes=":intersection_1_4_1_0 :intersection_1_4_5_0 :intersection_1_4_10_0 :intersection_1_4_11_0"/>
    <junction id=":intersection_1_4_15_0" type="internal" x="797.704" y="2402.839" incLanes=":intersection_1_4_11_0 road_2_4_2_1" intLanes=":intersection_1_4_1_0 :intersection_1_4_2_0 :intersection_1_4_4_0 :intersection_1_4_8_0"/>
    <junction id=":intersection_2_1_12_0" type="internal" x="1602.839" y="602.296" incLanes=":intersection_2_1_2_0 road_2_0_1_1" intLanes=":intersection_2_1_4_0 :intersection_2_1_5_0 :intersection_2_1_7_0 :intersection_2_1_11_0"/>
    <junction id=":intersection_2_1_13_0" type="internal" x="1602.296" y="597.161" incLanes=":intersection_2_1_5_0 road_1_1_0_1" intLanes=":intersection_2_1_2_0 :intersection_2_1_7_0 :intersection_2_1_8_0 :intersection_2_1_10_0"/>
    <junction id=":intersection_2_1_14_0" type="internal" x="1597.161" y="597.704" incLanes=":intersection_2_1_8_0 road_2_2_3_1" intLanes=":intersection_2_1_1_0 :intersection_2_1_5_0 :intersection_2_1_10_0 :intersection_2_1_11_0"/>
    <junction id=":intersection_2_1_15_0" type="internal" x="1597.704" y="602.839" incLanes=":intersection_2_1_11_0 road_3_1_2_1" intLanes=":intersection_2_1_1_0 :intersection_2_1_2_0 :intersection_2_1_4_0 :intersection_2_1_8_0"/>
    <junction id=":intersection_2_2_12_0" type="internal" x="1602.839" y="1202.296" incLanes=":intersection_2_2_2_0 road_2_1_1_1" intLanes=":intersection_2_2_4_0 :intersection_2_2_5_0 :intersection_2_2_7_0 :intersection_2_2_11_0"/>
    <junction id=":intersection_2_2_13_0" type="internal" x="1602.296" y="1197.161" incLanes=":intersection_2_2_5_0 road_1_2_0_1" intLanes=":intersection_2_2_2_0 :intersection_2_2_7_0 :intersection_2_2_8_0 :intersection_2_2_10_0"/>
    <junction id=":intersection_2_2_14_0" type="internal" x="1597.161" y="1197.704" incLanes=":intersection_2_2_8_0 road_2_3_3_1" intLanes=":intersection_2_2_1_0 :intersection_2_2_5_0 :intersection_2_2_10_0 :intersection_2_2_11_0"/>
    <junction id=":intersection_2_2_15_0" type="internal" x="1597.704" y="1202.839" incLanes=":intersection_2_2_11_0 road_3_2_2_1" intLanes=":intersection_2_2_1_0 :intersection_2_2_2_0 :intersection_2_2_4_0 :intersection_2_2_8_0"/>
    <junction id=":intersection_2_3_12_0" type="internal" x="1602.839" y="1802.296" incLanes=":intersection_2_3_2_0 road_2_2_1_1" intLanes=":intersection_2_3_4_0 :intersection_2_3_5_0 :intersection_2_3_7_0 :intersection_2_3_11_0"/>
    <junction id=":intersection_2_3_13_0" type="internal" x="1602.296" y="1797.161" incLanes=":intersection_2_3_5_0 road_1_3_0_1" intLanes=":intersection_2_3_2_0 :intersection_2_3_7_0 :intersection_2_3_8_0 :intersection_2_3_10_0"/>
    <junction id=":intersection_2_3_14_0" type="internal" x="1597.161" y="1797.704" incLanes=":intersection_2_3_8_0 road_2_4_3_1" intLanes=":intersection_2_3_1_0 :intersection_2_3_5_0 :intersection_2_3_10_0 :intersection_2_3_11_0"/>
    <junction id=":intersection_2_3_15_0" type="internal" x="1597.704" y="1802.839" incLanes=":intersection_2_3_11_0 road_3_3_2_1" intLanes=":intersection_2_3_1_0 :intersection_2_3_2_0 :intersection_2_3_4_0 :intersection_2_3_8_0"/>
    <junction id=":intersection_2_4_12_0" type="internal" x="1602.839" y="2402.296" incLanes=":intersection_2_4_2_0 road_2_3_1_1" intLanes=":intersection_2_4_4_0 :intersection_2_4_5_0 :intersection_2_4_7_0 :intersection_2_4_11_0"/>
    <junction id=":intersection_2_4_13_0" type="internal" x="1602.296" y="2397.161" incLanes=":intersection_2_4_5_0 road_1_4_0_1" intLanes=":intersection_2_4_2_0 :intersection_2_4_7_0 :intersection_2_4_8_0 :intersection_2_4_10_0"/>
    <junction id=":intersection_2_4_14_0" type="internal" x="1597.161" y="2397.704" incLanes=":intersection_2_4_8_0 road_2_5_3_1" intLanes=":intersection_2_4_1_0 :intersection_2_4_5_0 :intersection_2_4_10_0 :intersection_2_4_11_0"/>
    <junction id=":intersection_2_4_15_0" type="internal" x="1597.704" y="2402.839" incLanes=":intersection_2_4_11_0 road_3_4_2_1" intLanes=":intersection_2_4_1_0 :intersection_2_4_2_0 :intersection_2_4_4_0 :intersection_2_4_8_0"/>
    <junction id=":intersection_3_1_12_0" type="internal" x="2402.839" y="602.296" incLanes=":intersection_3_1_2_0 road_3_0_1_1" intLanes=":intersection_3_1_4_0 :intersection_3_1_5_0 :intersection_3_1_7_0 :intersection_3_1_11_0"/>
    <junction id=":intersection_3_1_13_0" type="internal" x="2402.296" y="597.161" incLanes=":intersection_3_1_5_0 road_2_1_0_1" intLanes=":intersection_3_1_2_0 :intersection_3_1_7_0 :intersection_3_1_8_0 :intersection_3_1_10_0"/>
    <junction id=":intersection_3_1_14_0" type="internal" x="2397.161" y="597.704" incLanes=":intersection_3_1_8_0 road_3_2_3_1" intLanes=":intersection_3_1_1_0 :intersection_3_1_5_0 :intersection_3_1_10_0 :intersection_3_1_11_0"/>
    <junction id=":intersection_3_1_15_0" type="internal" x="2397.704" y="602.839" incLanes=":intersection_3_1_11_0 road_4_1_2_1" intLanes=":intersection_3_1_1_0 :intersection_3_1_2_0 :intersection_3_1_4_0 :intersection_3_1_8_0"/>
    <junction id=":intersection_3_2_12_0" type="internal" x="2402.839" y="1202.296" incLanes=":intersection_3_2_2_0 road_3_1_1_1" intLanes=":intersection_3_2_4_0 :intersection_3_2_5_0 :intersection_3_2_7_0 :intersection_3_2_11_0"/>
    <junction id=":intersection_3_2_13_0" type="internal" x="2402.296" y="1197.161" incLanes=":intersection_3_2_5_0 road_2_2_0_1" intLanes=":intersection_3_2_2_0 :intersection_3_2_7_0 :intersection_3_2_8_0 :intersection_3_2_10_0"/>
    <junction id=":intersection_3_2_14_0" type="internal" x="2397.161" y="1197.704" incLanes=":intersection_3_2_8_0 road_3_3_3_1" intLanes=":intersection_3_2_1_0 :intersection_3_2_5_0 :intersection_3_2_10_0 :intersection_3_2_11_0"/>
    <junction id=":intersection_3_2_15_0" type="internal" x="2397.704" y="1202.839" incLanes=":intersection_3_2_11_0 road_4_2_2_1" intLanes=":intersection_3_2_1_0 :intersection_3_2_2_0 :intersection_3_2_4_0 :intersection_3_2_8_0"/>
    <junction id=":intersection_3_3_12_0" type="internal" x="2402.839" y="1802.296" incLanes=":intersection_3_3_2_0 road_3_2_1_1" intLanes=":intersection_3_3_4_0 :intersection_3_3_5_0 :intersection_3_3_7_0 :intersection_3_3_11_0"/>
    <junction id=":intersection_3_3_13_0" type="internal" x="2402.296" y="1797.161" incLanes=":intersection_3_3_5_0 road_2_3_0_1" intLanes=":intersection_3_3_2_0 :intersection_3_3_7_0 :intersection_3_3_8_0 :intersection_3_3_10_0"/>
    <junction id=":intersection_3_3_14_0" type="internal" x="2397.161" y="1797.704" incLanes=":intersection_3_3_8_0 road_3_4_3_1" intLanes=":intersection_3_3_1_0 :intersection_3_3_5_0 :intersection_3_3_10_0 :intersection_3_3_11_0"/>
    <junction id=":intersection_3_3_15_0" type="internal" x="2397.704" y="1802.839" incLanes=":intersection_3_3_11_0 road_4_3_2_1" intLanes=":intersection_3_3_1_0 :intersection_3_3_2_0 :intersection_3_3_4_0 :intersection_3_3_8_0"/>
    <junction id=":intersection_3_4_12_0" type="internal" x="2402.839" y="2402.296" incLanes=":intersection_3_4_2_0 road_3_3_1_1" intLanes=":intersection_3_4_4_0 :intersection_3_4_5_0 :intersection_3_4_7_0 :intersection_3_4_11_0"/>
    <junction id=":intersection_3_4_13_0" type="internal" x="2402.296" y="2397.161" incLanes=":intersection_3_4_5_0 road_2_4_0_1" intLanes=":intersection_3_4_2_0 :intersection_3_4_7_0 :intersection_3_4_8_0 :intersection_3_4_10_0"/>
    <junction id=":intersection_3_4_14_0" type="internal" x="2397.161" y="2397.704" incLanes=":intersection_3_4_8_0 road_3_5_3_1" intLanes=":intersection_3_4_1_0 :intersection_3_4_5_0 :intersection_3_4_10_0 :intersection_3_4_11_0"/>
    <junction id=":intersection_3_4_15_0" type="internal" x="2397.704" y="2402.839" incLanes=":intersection_3_4_11_0 road_4_4_2_1" intLanes=":intersection_3_4_1_0 :intersection_3_4_2_0 :intersection_3_4_4_0 :intersection_3_4_8_0"/>
    <junction id=":intersection_4_1_12_0" type="internal" x="3202.839" y="602.296" incLanes=":intersection_4_1_2_0 road_4_0_1_1" intLanes=":intersection_4_1_4_0 :intersection_4_1_5_0 :intersection_4_1_7_0 :intersection_4_1_11_0"/>
    <junction id=":intersection_4_1_13_0" type="internal" x="3202.296" y="597.161" incLanes=":intersection_4_1_5_0 road_3_1_0_1" intLanes=":intersection_4_1_2_0 :intersection_4_1_7_0 :intersection_4_1_8_0 :intersection_4_1_10_0"/>
    <junction id=":intersection_4_1_14_0" type="internal" x="3197.161" y="597.704" incLanes=":intersection_4_1_8_0 road_4_2_3_1" intLanes=":intersection_4_1_1_0 :intersection_4_1_5_0 :intersection_4_1_10_0 :intersection_4_1_11_0"/>
    <junction id=":intersection_4_1_15_0" type="internal" x="3197.704" y="602.839" incLanes=":intersection_4_1_11_0 road_5_1_2_1" intLanes=":intersection_4_1_1_0 :intersection_4_1_2_0 :intersection_4_1_4_0 :intersection_4_1_8_0"/>
    <junction id=":intersection_4_2_12_0" type="internal" x="3202.839" y="1202.296" incLanes=":intersection_4_2_2_0 road_4_1_1_1" intLanes=":intersection_4_2_4_0 :intersection_4_2_5_0 :intersection_4_2_7_0 :intersection_4_2_11_0"/>
    <junction id=":intersection_4_2_13_0" type="internal" x="3202.296" y="1197.161" incLanes=":intersection_4_2_5_0 road_3_2_0_1" intLanes=":intersection_4_2_2_0 :intersection_4_2_7_0 :intersection_4_2_8_0 :intersection_4_2_10_0"/>
    <junction id=":intersection_4_2_14_0" type="internal" x="3197.161" y="1197.704" incLanes=":intersection_4_2_8_0 road_4_3_3_1" intLanes=":intersection_4_2_1_0 :intersection_4_2_5_0 :intersection_4_2_10_0 :intersection_4_2_11_0"/>
    <junction id=":intersection_4_2_15_0" type="internal" x="3197.704" y="1202.839" incLanes=":intersection_4_2_11_0 road_5_2_2_1" intLanes=":intersection_4_2_1_0 :intersection_4_2_2_0 :intersection_4_2_4_0 :intersection_4_2_8_0"/>
    <junction id=":intersection_4_3_12_0" type="internal" x="3202.839" y="1802.296" incLanes=":intersection_4_3_2_0 road_4_2_1_1" intLanes=":intersection_4_3_4_0 :intersection_4_3_5_0 :intersection_4_3_7_0 :intersection_4_3_11_0"/>
    <junction id=":intersection_4_3_13_0" type="internal" x="3202.296" y="1797.161" incLanes=":intersection_4_3_5_0 road_3_3_0_1" intLanes=":intersection_4_3_2_0 :intersection_4_3_7_0 :intersection_4_3_8_0 :intersection_4_3_10_0"/>
    <junction id=":intersection_4_3_14_0" type="internal" x="3197.161" y="1797.704" incLanes=":intersection_4_3_8_0 road_4_4_3_1" intLanes=":intersection_4_3_1_0 :intersection_4_3_5_0 :intersection_4_3_10_0 :intersection_4_3_11_0"/>
    <junction id=":intersection_4_3_15_0" type="internal" x="3197.704" y="1802.839" incLanes=":intersection_4_3_11_0 road_5_3_2_1" intLanes=":intersection_4_3_1_0 :intersection_4_3_2_0 :intersection_4_3_4_0 :intersection_4_3_8_0"/>
    <junction id=":intersection_4_4_12_0" type="internal" x="3202.839" y="2402.296" incLanes=":intersection_4_4_2_0 road_4_3_1_1" intLanes=":intersection_4_4_4_0 :intersection_4_4_5_0 :intersection_4_4_7_0 :intersection_4_4_11_0"/>
    <junction id=":intersection_4_4_13_0" type="internal" x="3202.296" y="2397.161" incLanes=":intersection_4_4_5_0 road_3_4_0_1" intLanes=":intersection_4_4_2_0 :intersection_4_4_7_0 :intersection_4_4_8_0 :intersection_4_4_10_0"/>
    <junction id=":intersection_4_4_14_0" type="internal" x="3197.161" y="2397.704" incLanes=":intersection_4_4_8_0 road_4_5_3_1" intLanes=":intersection_4_4_1_0 :intersection_4_4_5_0 :intersection_4_4_10_0 :intersection_4_4_11_0"/>
    <junction id=":intersection_4_4_15_0" type="internal" x="3197.704" y="2402.839" incLanes=":intersection_4_4_11_0 road_5_4_2_1" intLanes=":intersection_4_4_1_0 :intersection_4_4_2_0 :intersection_4_4_4_0 :intersection_4_4_8_0"/>

    <connection from="road_0_1_0" to="road_1_1_3" fromLane="0" toLane="0" via=":intersection_1_1_9_0" tl="intersection_1_1" linkIndex="9" dir="r" state="O"/>
    <connection from="road_0_1_0" to="road_1_1_0" fromLane="1" toLane="1" via=":intersection_1_1_10_0" tl="intersection_1_1" linkIndex="10" dir="s" state="o"/>
    <connection from="road_0_1_0" to="road_1_1_1" fromLane="2" toLane="2" via=":intersection_1_1_11_0" tl="intersection_1_1" linkIndex="11" dir="l" state="o"/>
    <connection from="road_0_2_0" to="road_1_2_3" fromLane="0" toLane="0" via=":intersection_1_2_9_0" tl="intersection_1_2" linkIndex="9" dir="r" state="O"/>
    <connection from="road_0_2_0" to="road_1_2_0" fromLane="1" toLane="1" via=":intersection_1_2_10_0" tl="intersection_1_2" linkIndex="10" dir="s" state="o"/>
    <connection from="road_0_2_0" to="road_1_2_1" fromLane="2" toLane="2" via=":intersection_1_2_11_0" tl="intersection_1_2" linkIndex="11" dir="l" state="o"/>
    <connection from="road_0_3_0" to="road_1_3_3" fromLane="0" toLane="0" via=":intersection_1_3_9_0" tl="intersection_1_3" linkIndex="9" dir="r" state="O"/>
    <connection from="road_0_3_0" to="road_1_3_0" fromLane="1" toLane="1" via=":intersection_1_3_10_0" tl="intersection_1_3" linkIndex="10" dir="s" state="o"/>
    <connection from="road_0_3_0" to="road_1_3_1" fromLane="2" toLane="2" via=":intersection_1_3_11_0" tl="intersection_1_3" linkIndex="11" dir="l" state="o"/>
    <connection from="road_0_4_0" to="road_1_4_3" fromLane="0" toLane="0" via=":intersection_1_4_9_0" tl="intersection_1_4" linkIndex="9" dir="r" state="O"/>
    <connection from="road_0_4_0" to="road_1_4_0" fromLane="1" toLane="1" via=":intersection_1_4_10_0" tl="intersection_1_4" linkIndex="10" dir="s" state="o"/>
    <connection from="road_0_4_0" to="road_1_4_1" fromLane="2" toLane="2" via=":intersection_1_4_11_0" tl="intersection_1_4" linkIndex="11" dir="l" state="o"/>
    <connection from="road_1_0_1" to="road_1_1_0" fromLane="0" toLane="0" via=":intersection_1_1_6_0" tl="intersection_1_1" linkIndex="6" dir="r" state="O"/>
    <connection from="road_1_0_1" to="road_1_1_1" fromLane="1" toLane="1" via=":intersection_1_1_7_0" tl="intersection_1_1" linkIndex="7" dir="s" state="O"/>
    <connection from="road_1_0_1" to="road_1_1_2" fromLane="2" toLane="2" via=":intersection_1_1_8_0" tl="intersection_1_1" linkIndex="8" dir="l" state="o"/>
    <connection from="road_1_1_0" to="road_2_1_3" fromLane="0" toLane="0" via=":intersection_2_1_9_0" tl="intersection_2_1" linkIndex="9" dir="r" state="O"/>
    <connection from="road_1_1_0" to="road_2_1_0" fromLane="1" toLane="1" via=":intersection_2_1_10_0" tl="intersection_2_1" linkIndex="10" dir="s" state="o"/>
    <connection from="road_1_1_0" to="road_2_1_1" fromLane="2" toLane="2" via=":intersection_2_1_11_0" tl="intersection_2_1" linkIndex="11" dir="l" state="o"/>
    <connection from="road_1_1_1" to="road_1_2_0" fromLane="0" toLane="0" via=":intersection_1_2_6_0" tl="intersection_1_2" linkIndex="6" dir="r" state="O"/>
    <connection from="road_1_1_1" to="road_1_2_1" fromLane="1" toLane="1" via=":intersection_1_2_7_0" tl="intersection_1_2" linkIndex="7" dir="s" state="O"/>
    <connection from="road_1_1_1" to="road_1_2_2" fromLane="2" toLane="2" via=":intersection_1_2_8_0" tl="intersection_1_2" linkIndex="8" dir="l" state="o"/>
    <connection from="road_1_2_0" to="road_2_2_3" fromLane="0" toLane="0" via=":intersection_2_2_9_0" tl="intersection_2_2" linkIndex="9" dir="r" state="O"/>
    <connection from="road_1_2_0" to="road_2_2_0" fromLane="1" toLane="1" via=":intersection_2_2_10_0" tl="intersection_2_2" linkIndex="10" dir="s" state="o"/>
    <connection from="road_1_2_0" to="road_2_2_1" fromLane="2" toLane="2" via=":intersection_2_2_11_0" tl="intersection_2_2" linkIndex="11" dir="l" state="o"/>
    <connection from="road_1_2_1" to="road_1_3_0" fromLane="0" toLane="0" via=":intersection_1_3_6_0" tl="intersection_1_3" linkIndex="6" dir="r" state="O"/>
    <connection from="road_1_2_1" to="road_1_3_1" fromLane="1" toLane="1" via=":intersection_1_3_7_0" tl="intersection_1_3" linkIndex="7" dir="s" state="O"/>
    <connection from="road_1_2_1" to="road_1_3_2" fromLane="2" toLane="2" via=":intersection_1_3_8_0" tl="intersection_1_3" linkIndex="8" dir="l" state="o"/>
    <connection from="road_1_2_3" to="road_1_1_2" fromLane="0" toLane="0" via=":intersection_1_1_0_0" tl="intersection_1_1" linkIndex="0" dir="r" state="O"/>
    <connection from="road_1_2_3" to="road_1_1_3" fromLane="1" toLane="1" via=":intersection_1_1_1_0" tl="intersection_1_1" linkIndex="1" dir="s" state="O"/>
    <connection from="road_1_2_3" to="road_1_1_0" fromLane="2" toLane="2" via=":intersection_1_1_2_0" tl="intersection_1_1" linkIndex="2" dir="l" state="o"/>
    <connection from="road_1_3_0" to="road_2_3_3" fromLane="0" toLane="0" via=":intersection_2_3_9_0" tl="intersection_2_3" linkIndex="9" dir="r" state="O"/>
    <connection from="road_1_3_0" to="road_2_3_0" fromLane="1" toLane="1" via=":intersection_2_3_10_0" tl="intersection_2_3" linkIndex="10" dir="s" state="o"/>
    <connection from="road_1_3_0" to="road_2_3_1" fromLane="2" toLane="2" via=":intersection_2_3_11_0" tl="intersection_2_3" linkIndex="11" dir="l" state="o"/>
    <connection from="road_1_3_1" to="road_1_4_0" fromLane="0" toLane="0" via=":intersection_1_4_6_0" tl="intersection_1_4" linkIndex="6" dir="r" state="O"/>
    <connection from="road_1_3_1" to="road_1_4_1" fromLane="1" toLane="1" via=":intersection_1_4_7_0" tl="intersection_1_4" linkIndex="7" dir="s" state="O"/>
    <connection from="road_1_3_1" to="road_1_4_2" fromLane="2" toLane="2" via=":intersection_1_4_8_0" tl="intersection_1_4" linkIndex="8" dir="l" state="o"/>
    <connection from="road_1_3_3" to="road_1_2_2" fromLane="0" toLane="0" via=":intersection_1_2_0_0" tl="intersection_1_2" linkIndex="0" dir="r" state="O"/>
    <connection from="road_1_3_3" to="road_1_2_3" fromLane="1" toLane="1" via=":intersection_1_2_1_0" tl="intersection_1_2" linkIndex="1" dir="s" state="O"/>
    <connection from="road_1_3_3" to="road_1_2_0" fromLane="2" toLane="2" via=":intersection_1_2_2_0" tl="intersection_1_2" linkIndex="2" dir="l" state="o"/>
    <connection from="road_1_4_0" to="road_2_4_3" fromLane="0" toLane="0" via=":intersection_2_4_9_0" tl="intersection_2_4" linkIndex="9" dir="r" state="O"/>
    <connection from="road_1_4_0" to="road_2_4_0" fromLane="1" toLane="1" via=":intersection_2_4_10_0" tl="intersection_2_4" linkIndex="10" dir="s" state="o"/>
    <connection from="road_1_4_0" to="road_2_4_1" fromLane="2" toLane="2" via=":intersection_2_4_11_0" tl="intersection_2_4" linkIndex="11" dir="l" state="o"/>
    <connection from="road_1_4_3" to="road_1_3_2" fromLane="0" toLane="0" via=":intersection_1_3_0_0" tl="intersection_1_3" linkIndex="0" dir="r" state="O"/>
    <connection from="road_1_4_3" to="road_1_3_3" fromLane="1" toLane="1" via=":intersection_1_3_1_0" tl="intersection_1_3" linkIndex="1" dir="s" state="O"/>
    <connection from="road_1_4_3" to="road_1_3_0" fromLane="2" toLane="2" via=":intersection_1_3_2_0" tl="intersection_1_3" linkIndex="2" dir="l" state="o"/>
    <connection from="road_1_5_3" to="road_1_4_2" fromLane="0" toLane="0" via=":intersection_1_4_0_0" tl="intersection_1_4" linkIndex="0" dir="r" state="O"/>
    <connection from="road_1_5_3" to="road_1_4_3" fromLane="1" toLane="1" via=":intersection_1_4_1_0" tl="intersection_1_4" linkIndex="1" dir="s" state="O"/>
    <connection from="road_1_5_3" to="road_1_4_0" fromLane="2" toLane="2" via=":intersection_1_4_2_0" tl="intersection_1_4" linkIndex="2" dir="l" state="o"/>
    <connection from="road_2_0_1" to="road_2_1_0" fromLane="0" toLane="0" via=":intersection_2_1_6_0" tl="intersection_2_1" linkIndex="6" dir="r" state="O"/>
    <connection from="road_2_0_1" to="road_2_1_1" fromLane="1" toLane="1" via=":intersection_2_1_7_0" tl="intersection_2_1" linkIndex="7" dir="s" state="O"/>
    <connection from="road_2_0_1" to="road_2_1_2" fromLane="2" toLane="2" via=":intersection_2_1_8_0" tl="intersection_2_1" linkIndex="8" dir="l" state="o"/>
    <connection from="road_2_1_0" to="road_3_1_3" fromLane="0" toLane="0" via=":intersection_3_1_9_0" tl="intersection_3_1" linkIndex="9" dir="r" state="O"/>
    <connection from="road_2_1_0" to="road_3_1_0" fromLane="1" toLane="1" via=":intersection_3_1_10_0" tl="intersection_3_1" linkIndex="10" dir="s" state="o"/>
    <connection from="road_2_1_0" to="road_3_1_1" fromLane="2" toLane="2" via=":intersection_3_1_11_0" tl="intersection_3_1" linkIndex="11" dir="l" state="o"/>
    <connection from="road_2_1_1" to="road_2_2_0" fromLane="0" toLane="0" via=":intersection_2_2_6_0" tl="intersection_2_2" linkIndex="6" dir="r" state="O"/>
    <connection from="road_2_1_1" to="road_2_2_1" fromLane="1" toLane="1" via=":intersection_2_2_7_0" tl="intersection_2_2" linkIndex="7" dir="s" state="O"/>
    <connection from="road_2_1_1" to="road_2_2_2" fromLane="2" toLane="2" via=":intersection_2_2_8_0" tl="intersection_2_2" linkIndex="8" dir="l" state="o"/>
    <connection from="road_2_1_2" to="road_1_1_1" fromLane="0" toLane="0" via=":intersection_1_1_3_0" tl="intersection_1_1" linkIndex="3" dir="r" state="O"/>
    <connection from="road_2_1_2" to="road_1_1_2" fromLane="1" toLane="1" via=":intersection_1_1_4_0" tl="intersection_1_1" linkIndex="4" dir="s" state="o"/>
    <connection from="road_2_1_2" to="road_1_1_3" fromLane="2" toLane="2" via=":intersection_1_1_5_0" tl="intersection_1_1" linkIndex="5" dir="l" state="o"/>
    <connection from="road_2_2_0" to="road_3_2_3" fromLane="0" toLane="0" via=":intersection_3_2_9_0" tl="intersection_3_2" linkIndex="9" dir="r" state="O"/>
    <connection from="road_2_2_0" to="road_3_2_0" fromLane="1" toLane="1" via=":intersection_3_2_10_0" tl="intersection_3_2" linkIndex="10" dir="s" state="o"/>
    <connection from="road_2_2_0" to="road_3_2_1" fromLane="2" toLane="2" via=":intersection_3_2_11_0" tl="intersection_3_2" linkIndex="11" dir="l" state="o"/>
    <connection from="road_2_2_1" to="road_2_3_0" fromLane="0" toLane="0" via=":intersection_2_3_6_0" tl="intersection_2_3" linkIndex="6" dir="r" state="O"/>
    <connection from="road_2_2_1" to="road_2_3_1" fromLane="1" toLane="1" via=":intersection_2_3_7_0" tl="intersection_2_3" linkIndex="7" dir="s" state="O"/>
    <connection from="road_2_2_1" to="road_2_3_2" fromLane="2" toLane="2" via=":intersection_2_3_8_0" tl="intersection_2_3" linkIndex="8" dir="l" state="o"/>
    <connection from="road_2_2_2" to="road_1_2_1" fromLane="0" toLane="0" via=":intersection_1_2_3_0" tl="intersection_1_2" linkIndex="3" dir="r" state="O"/>
    <connection from="road_2_2_2" to="road_1_2_2" fromLane="1" toLane="1" via=":intersection_1_2_4_0" tl="intersection_1_2" linkIndex="4" dir="s" state="o"/>
    <connection from="road_2_2_2" to="road_1_2_3" fromLane="2" toLane="2" via=":intersection_1_2_5_0" tl="intersection_1_2" linkIndex="5" dir="l" state="o"/>
    <connection from="road_2_2_3" to="road_2_1_2" fromLane="0" toLane="0" via=":intersection_2_1_0_0" tl="intersection_2_1" linkIndex="0" dir="r" state="O"/>
    <connection from="road_2_2_3" to="road_2_1_3" fromLane="1" toLane="1" via=":intersection_2_1_1_0" tl="intersection_2_1" linkIndex="1" dir="s" state="O"/>
    <connection from="road_2_2_3" to="road_2_1_0" fromLane="2" toLane="2" via=":intersection_2_1_2_0" tl="intersection_2_1" linkIndex="2" dir="l" state="o"/>
    <connection from="road_2_3_0" to="road_3_3_3" fromLane="0" toLane="0" via=":intersection_3_3_9_0" tl="intersection_3_3" linkIndex="9" dir="r" state="O"/>
    <connection from="road_2_3_0" to="road_3_3_0" fromLane="1" toLane="1" via=":intersection_3_3_10_0" tl="intersection_3_3" linkIndex="10" dir="s" state="o"/>
    <connection from="road_2_3_0" to="road_3_3_1" fromLane="2" toLane="2" via=":intersection_3_3_11_0" tl="intersection_3_3" linkIndex="11" dir="l" state="o"/>
    <connection from="road_2_3_1" to="road_2_4_0" fromLane="0" toLane="0" via=":intersection_2_4_6_0" tl="intersection_2_4" linkIndex="6" dir="r" state="O"/>
    <connection from="road_2_3_1" to="road_2_4_1" fromLane="1" toLane="1" via=":intersection_2_4_7_0" tl="intersection_2_4" linkIndex="7" dir="s" state="O"/>
    <connection from="road_2_3_1" to="road_2_4_2" fromLane="2" toLane="2" via=":intersection_2_4_8_0" tl="intersection_2_4" linkIndex="8" dir="l" state="o"/>
    <connection from="road_2_3_2" to="road_1_3_1" fromLane="0" toLane="0" via=":intersection_1_3_3_0" tl="intersection_1_3" linkIndex="3" dir="r" state="O"/>
    <connection from="road_2_3_2" to="road_1_3_2" fromLane="1" toLane="1" via=":intersection_1_3_4_0" tl="intersection_1_3" linkIndex="4" dir="s" state="o"/>
    <connection from="road_2_3_2" to="road_1_3_3" fromLane="2" toLane="2" via=":intersection_1_3_5_0" tl="intersection_1_3" linkIndex="5" dir="l" state="o"/>
    <connection from="road_2_3_3" to="road_2_2_2" fromLane="0" toLane="0" via=":intersection_2_2_0_0" tl="intersection_2_2" linkIndex="0" dir="r" state="O"/>
    <connection from="road_2_3_3" to="road_2_2_3" fromLane="1" toLane="1" via=":intersection_2_2_1_0" tl="intersection_2_2" linkIndex="1" dir="s" state="O"/>
    <connection from="road_2_3_3" to="road_2_2_0" fromLane="2" toLane="2" via=":intersection_2_2_2_0" tl="intersection_2_2" linkIndex="2" dir="l" state="o"/>
    <connection from="road_2_4_0" to="road_3_4_3" fromLane="0" toLane="0" via=":intersection_3_4_9_0" tl="intersection_3_4" linkIndex="9" dir="r" state="O"/>
    <connection from="road_2_4_0" to="road_3_4_0" fromLane="1" toLane="1" via=":intersection_3_4_10_0" tl="intersection_3_4" linkIndex="10" dir="s" state="o"/>
    <connection from="road_2_4_0" to="road_3_4_1" fromLane="2" toLane="2" via=":intersection_3_4_11_0" tl="intersection_3_4" linkIndex="11" dir="l" state="o"/>
    <connection from="road_2_4_2" to="road_1_4_1" fromLane="0" toLane="0" via=":intersection_1_4_3_0" tl="intersection_1_4" linkIndex="3" dir="r" state="O"/>
    <connection from="road_2_4_2" to="road_1_4_2" fromLane="1" toLane="1" via=":intersection_1_4_4_0" tl="intersection_1_4" linkIndex="4" dir="s" state="o"/>
    <connection from="road_2_4_2" to="road_1_4_3" fromLane="2" toLane="2" via=":intersection_1_4_5_0" tl="intersection_1_4" linkIndex="5" dir="l" state="o"/>
    <connection from="road_2_4_3" to="road_2_3_2" fromLane="0" toLane="0" via=":intersection_2_3_0_0" tl="intersection_2_3" linkIndex="0" dir="r" state="O"/>
    <connection from="road_2_4_3" to="road_2_3_3" fromLane="1" toLane="1" via=":intersection_2_3_1_0" tl="intersection_2_3" linkIndex="1" dir="s" state="O"/>
    <connection from="road_2_4_3" to="road_2_3_0" fromLane="2" toLane="2" via=":intersection_2_3_2_0" tl="intersection_2_3" linkIndex="2" dir="l" state="o"/>
    <connection from="road_2_5_3" to="road_2_4_2" fromLane="0" toLane="0" via=":intersection_2_4_0_0" tl="intersection_2_4" linkIndex="0" dir="r" state="O"/>
    <connection from="road_2_5_3" to="road_2_4_3" fromLane="1" toLane="1" via=":intersection_2_4_1_0" tl="intersection_2_4" linkIndex="1" dir="s" state="O"/>
    <connection from="road_2_5_3" to="road_2_4_0" fromLane="2" toLane="2" via=":intersection_2_4_2_0" tl="intersection_2_4" linkIndex="2" dir="l" state="o"/>
    <connection from="road_3_0_1" to="road_3_1_0" fromLane="0" toLane="0" via=":intersection_3_1_6_0" tl="intersection_3_1" linkIndex="6" dir="r" state="O"/>
    <connection from="road_3_0_1" to="road_3_1_1" fromLane="1" toLane="1" via=":intersection_3_1_7_0" tl="intersection_3_1" linkIndex="7" dir="s" state="O"/>
    <connection from="road_3_0_1" to="road_3_1_2" fromLane="2" toLane="2" via=":intersection_3_1_8_0" tl="intersection_3_1" linkIndex="8" dir="l" state="o"/>
    <connection from="road_3_1_0" to="road_4_1_3" fromLane="0" toLane="0" via=":intersection_4_1_9_0" tl="intersection_4_1" linkIndex="9" dir="r" state="O"/>
    <connection from="road_3_1_0" to="road_4_1_0" fromLane="1" toLane="1" via=":intersection_4_1_10_0" tl="intersection_4_1" linkIndex="10" dir="s" state="o"/>
    <connection from="road_3_1_0" to="road_4_1_1" fromLane="2" toLane="2" via=":intersection_4_1_11_0" tl="intersection_4_1" linkIndex="11" dir="l" state="o"/>
    <connection from="road_3_1_1" to="road_3_2_0" fromLane="0" toLane="0" via=":intersection_3_2_6_0" tl="intersection_3_2" linkIndex="6" dir="r" state="O"/>
    <connection from="road_3_1_1" to="road_3_2_1" fromLane="1" toLane="1" via=":intersection_3_2_7_0" tl="intersection_3_2" linkIndex="7" dir="s" state="O"/>
    <connection from="road_3_1_1" to="road_3_2_2" fromLane="2" toLane="2" via=":intersection_3_2_8_0" tl="intersection_3_2" linkIndex="8" dir="l" state="o"/>
    <connection from="road_3_1_2" to="road_2_1_1" fromLane="0" toLane="0" via=":intersection_2_1_3_0" tl="intersection_2_1" linkIndex="3" dir="r" state="O"/>
    <connection from="road_3_1_2" to="road_2_1_2" fromLane="1" toLane="1" via=":intersection_2_1_4_0" tl="intersection_2_1" linkIndex="4" dir="s" state="o"/>
    <connection from="road_3_1_2" to="road_2_1_3" fromLane="2" toLane="2" via=":intersection_2_1_5_0" tl="intersection_2_1" linkIndex="5" dir="l" state="o"/>
    <connection from="road_3_2_0" to="road_4_2_3" fromLane="0" toLane="0" via=":intersection_4_2_9_0" tl="intersection_4_2" linkIndex="9" dir="r" state="O"/>
    <connection from="road_3_2_0" to="road_4_2_0" fromLane="1" toLane="1" via=":intersection_4_2_10_0" tl="intersection_4_2" linkIndex="10" dir="s" state="o"/>
    <connection from="road_3_2_0" to="road_4_2_1" fromLane="2" toLane="2" via=":intersection_4_2_11_0" tl="intersection_4_2" linkIndex="11" dir="l" state="o"/>
    <connection from="road_3_2_1" to="road_3_3_0" fromLane="0" toLane="0" via=":intersection_3_3_6_0" tl="intersection_3_3" linkIndex="6" dir="r" state="O"/>
    <connection from="road_3_2_1" to="road_3_3_1" fromLane="1" toLane="1" via=":intersection_3_3_7_0" tl="intersection_3_3" linkIndex="7" dir="s" state="O"/>
    <connection from="road_3_2_1" to="road_3_3_2" fromLane="2" toLane="2" via=":intersection_3_3_8_0" tl="intersection_3_3" linkIndex="8" dir="l" state="o"/>
    <connection from="road_3_2_2" to="road_2_2_1" fromLane="0" toLane="0" via=":intersection_2_2_3_0" tl="intersection_2_2" linkIndex="3" dir="r" state="O"/>
    <connection from="road_3_2_2" to="road_2_2_2" fromLane="1" toLane="1" via=":intersection_2_2_4_0" tl="intersection_2_2" linkIndex="4" dir="s" state="o"/>
    <connection from="road_3_2_2" to="road_2_2_3" fromLane="2" toLane="2" via=":intersection_2_2_5_0" tl="intersection_2_2" linkIndex="5" dir="l" state="o"/>
    <connection from="road_3_2_3" to="road_3_1_2" fromLane="0" toLane="0" via=":intersection_3_1_0_0" tl="intersection_3_1" linkIndex="0" dir="r" state="O"/>
    <connection from="road_3_2_3" to="road_3_1_3" fromLane="1" toLane="1" via=":intersection_3_1_1_0" tl="intersection_3_1" linkIndex="1" dir="s" state="O"/>
    <connection from="road_3_2_3" to="road_3_1_0" fromLane="2" toLane="2" via=":intersection_3_1_2_0" tl="intersection_3_1" linkIndex="2" dir="l" state="o"/>
    <connection from="road_3_3_0" to="road_4_3_3" fromLane="0" toLane="0" via=":intersection_4_3_9_0" tl="intersection_4_3" linkIndex="9" dir="r" state="O"/>
    <connection from="road_3_3_0" to="road_4_3_0" fromLane="1" toLane="1" via=":intersection_4_3_10_0" tl="intersection_4_3" linkIndex="10" dir="s" state="o"/>
    <connection from="road_3_3_0" to="road_4_3_1" fromLane="2" toLane="2" via=":intersection_4_3_11_0" tl="intersection_4_3" linkIndex="11" dir="l" state="o"/>
    <connection from="road_3_3_1" to="road_3_4_0" fromLane="0" toLane="0" via=":intersection_3_4_6_0" tl="intersection_3_4" linkIndex="6" dir="r" state="O"/>
    <connection from="road_3_3_1" to="road_3_4_1" fromLane="1" toLane="1" via=":intersection_3_4_7_0" tl="intersection_3_4" linkIndex="7" dir="s" state="O"/>
    <connection from="road_3_3_1" to="road_3_4_2" fromLane="2" toLane="2" via=":intersection_3_4_8_0" tl="intersection_3_4" linkIndex="8" dir="l" state="o"/>
    <connection from="road_3_3_2" to="road_2_3_1" fromLane="0" toLane="0" via=":intersection_2_3_3_0" tl="intersection_2_3" linkIndex="3" dir="r" state="O"/>
    <connection from="road_3_3_2" to="road_2_3_2" fromLane="1" toLane="1" via=":intersection_2_3_4_0" tl="intersection_2_3" linkIndex="4" dir="s" state="o"/>
    <connection from="road_3_3_2" to="road_2_3_3" fromLane="2" toLane="2" via=":intersection_2_3_5_0" tl="intersection_2_3" linkIndex="5" dir="l" state="o"/>
    <connection from="road_3_3_3" to="road_3_2_2" fromLane="0" toLane="0" via=":intersection_3_2_0_0" tl="intersection_3_2" linkIndex="0" dir="r" state="O"/>
    <connection from="road_3_3_3" to="road_3_2_3" fromLane="1" toLane="1" via=":intersection_3_2_1_0" tl="intersection_3_2" linkIndex="1" dir="s" state="O"/>
    <connection from="road_3_3_3" to="road_3_2_0" fromLane="2" toLane="2" via=":intersection_3_2_2_0" tl="intersection_3_2" linkIndex="2" dir="l" state="o"/>
    <connection from="road_3_4_0" to="road_4_4_3" fromLane="0" toLane="0" via=":intersection_4_4_9_0" tl="intersection_4_4" linkIndex="9" dir="r" state="O"/>
    <connection from="road_3_4_0" to="road_4_4_0" fromLane="1" toLane="1" via=":intersection_4_4_10_0" tl="intersection_4_4" linkIndex="10" dir="s" state="o"/>
    <connection from="road_3_4_0" to="road_4_4_1" fromLane="2" toLane="2" via=":intersection_4_4_11_0" tl="intersection_4_4" linkIndex="11" dir="l" state="o"/>
    <connection from="road_3_4_2" to="road_2_4_1" fromLane="0" toLane="0" via=":intersection_2_4_3_0" tl="intersection_2_4" linkIndex="3" dir="r" state="O"/>
    <connection from="road_3_4_2" to="road_2_4_2" fromLane="1" toLane="1" via=":intersection_2_4_4_0" tl="intersection_2_4" linkIndex="4" dir="s" state="o"/>
    <connection from="road_3_4_2" to="road_2_4_3" fromLane="2" toLane="2" via=":intersection_2_4_5_0" tl="intersection_2_4" linkIndex="5" dir="l" state="o"/>
    <connection from="road_3_4_3" to="road_3_3_2" fromLane="0" toLane="0" via=":intersection_3_3_0_0" tl="intersection_3_3" linkIndex="0" dir="r" state="O"/>
    <connection from="road_3_4_3" to="road_3_3_3" fromLane="1" toLane="1" via=":intersection_3_3_1_0" tl="intersection_3_3" linkIndex="1" dir="s" state="O"/>
    <connection from="road_3_4_3" to="road_3_3_0" fromLane="2" toLane="2" via=":intersection_3_3_2_0" tl="intersection_3_3" linkIndex="2" dir="l" state="o"/>
    <connection from="road_3_5_3" to="road_3_4_2" fromLane="0" toLane="0" via=":intersection_3_4_0_0" tl="intersection_3_4" linkIndex="0" dir="r" state="O"/>
    <connection from="road_3_5_3" to="road_3_4_3" fromLane="1" toLane="1" via=":intersection_3_4_1_0" tl="intersection_3_4" linkIndex="1" dir="s" state="O"/>
    <connection from="road_3_5_3" to="road_3_4_0" fromLane="2" toLane="2" via=":intersection_3_4_2_0" tl="intersection_3_4" linkIndex="2" dir="l" state="o"/>
    <connection from="road_4_0_1" to="road_4_1_0" fromLane="0" toLane="0" via=":intersection_4_1_6_0" tl="intersection_4_1" linkIndex="6" dir="r" state="O"/>
    <connection from="road_4_0_1" to="road_4_1_1" fromLane="1" toLane="1" via=":intersection_4_1_7_0" tl="intersection_4_1" linkIndex="7" dir="s" state="O"/>
    <connection from="road_4_0_1" to="road_4_1_2" fromLane="2" toLane="2" via=":intersection_4_1_8_0" tl="intersection_4_1" linkIndex="8" dir="l" state="o"/>
    <connection from="road_4_1_1" to="road_4_2_0" fromLane="0" toLane="0" via=":intersection_4_2_6_0" tl="intersection_4_2" linkIndex="6" dir="r" state="O"/>
    <connection from="road_4_1_1" to="road_4_2_1" fromLane="1" toLane="1" via=":intersection_4_2_7_0" tl="intersection_4_2" linkIndex="7" dir="s" state="O"/>
    <connection from="road_4_1_1" to="road_4_2_2" fromLane="2" toLane="2" via=":intersection_4_2_8_0" tl="intersection_4_2" linkIndex="8" dir="l" state="o"/>
    <connection from="road_4_1_2" to="road_3_1_1" fromLane="0" toLane="0" via=":intersection_3_1_3_0" tl="intersection_3_1" linkIndex="3" dir="r" state="O"/>
    <connection from="road_4_1_2" to="road_3_1_2" fromLane="1" toLane="1" via=":intersection_3_1_4_0" tl="intersection_3_1" linkIndex="4" dir="s" state="o"/>
    <connection from="road_4_1_2" to="road_3_1_3" fromLane="2" toLane="2" via=":intersection_3_1_5_0" tl="intersection_3_1" linkIndex="5" dir="l" state="o"/>
    <connection from="road_4_2_1" to="road_4_3_0" fromLane="0" toLane="0" via=":intersection_4_3_6_0" tl="intersection_4_3" linkIndex="6" dir="r" state="O"/>
    <connection from="road_4_2_1" to="road_4_3_1" fromLane="1" toLane="1" via=":intersection_4_3_7_0" tl="intersection_4_3" linkIndex="7" dir="s" state="O"/>
    <connection from="road_4_2_1" to="road_4_3_2" fromLane="2" toLane="2" via=":intersection_4_3_8_0" tl="intersection_4_3" linkIndex="8" dir="l" state="o"/>
    <connection from="road_4_2_2" to="road_3_2_1" fromLane="0" toLane="0" via=":intersection_3_2_3_0" tl="intersection_3_2" linkIndex="3" dir="r" state="O"/>
    <connection from="road_4_2_2" to="road_3_2_2" fromLane="1" toLane="1" via=":intersection_3_2_4_0" tl="intersection_3_2" linkIndex="4" dir="s" state="o"/>
    <connection from="road_4_2_2" to="road_3_2_3" fromLane="2" toLane="2" via=":intersection_3_2_5_0" tl="intersection_3_2" linkIndex="5" dir="l" state="o"/>
    <connection from="road_4_2_3" to="road_4_1_2" fromLane="0" toLane="0" via=":intersection_4_1_0_0" tl="intersection_4_1" linkIndex="0" dir="r" state="O"/>
    <connection from="road_4_2_3" to="road_4_1_3" fromLane="1" toLane="1" via=":intersection_4_1_1_0" tl="intersection_4_1" linkIndex="1" dir="s" state="O"/>
    <connection from="road_4_2_3" to="road_4_1_0" fromLane="2" toLane="2" via=":intersection_4_1_2_0" tl="intersection_4_1" linkIndex="2" dir="l" state="o"/>
    <connection from="road_4_3_1" to="road_4_4_0" fromLane="0" toLane="0" via=":intersection_4_4_6_0" tl="intersection_4_4" linkIndex="6" dir="r" state="O"/>
    <connection from="road_4_3_1" to="road_4_4_1" fromLane="1" toLane="1" via=":intersection_4_4_7_0" tl="intersection_4_4" linkIndex="7" dir="s" state="O"/>
    <connection from="road_4_3_1" to="road_4_4_2" fromLane="2" toLane="2" via=":intersection_4_4_8_0" tl="intersection_4_4" linkIndex="8" dir="l" state="o"/>
    <connection from="road_4_3_2" to="road_3_3_1" fromLane="0" toLane="0" via=":intersection_3_3_3_0" tl="intersection_3_3" linkIndex="3" dir="r" state="O"/>
    <connection from="road_4_3_2" to="road_3_3_2" fromLane="1" toLane="1" via=":intersection_3_3_4_0" tl="intersection_3_3" linkIndex="4" dir="s" state="o"/>
    <connection from="road_4_3_2" to="road_3_3_3" fromLane="2" toLane="2" via=":intersection_3_3_5_0" tl="intersection_3_3" linkIndex="5" dir="l" state="o"/>
    <connection from="road_4_3_3" to="road_4_2_2" fromLane="0" toLane="0" via=":intersection_4_2_0_0" tl="intersection_4_2" linkIndex="0" dir="r" state="O"/>
    <connection from="road_4_3_3" to="road_4_2_3" fromLane="1" toLane="1" via=":intersection_4_2_1_0" tl="intersection_4_2" linkIndex="1" dir="s" state="O"/>
    <connection from="road_4_3_3" to="road_4_2_0" fromLane="2" toLane="2" via=":intersection_4_2_2_0" tl="intersection_4_2" linkIndex="2" dir="l" state="o"/>
    <connection from="road_4_4_2" to="road_3_4_1" fromLane="0" toLane="0" via=":intersection_3_4_3_0" tl="intersection_3_4" linkIndex="3" dir="r" state="O"/>
    <connection from="road_4_4_2" to="road_3_4_2" fromLane="1" toLane="1" via=":intersection_3_4_4_0" tl="intersection_3_4" linkIndex="4" dir="s" state="o"/>
    <connection from="road_4_4_2" to="road_3_4_3" fromLane="2" toLane="2" via=":intersection_3_4_5_0" tl="intersection_3_4" linkIndex="5" dir="l" state="o"/>
    <connection from="road_4_4_3" to="road_4_3_2" fromLane="0" toLane="0" via=":intersection_4_3_0_0" tl="intersection_4_3" linkIndex="0" dir="r" state="O"/>
    <connection from="road_4_4_3" to="road_4_3_3" fromLane="1" toLane="1" via=":intersection_4_3_1_0" tl="intersection_4_3" linkIndex="1" dir="s" state="O"/>
    <connection from="road_4_4_3" to="road_4_3_0" fromLane="2" toLane="2" via=":intersection_4_3_2_0" tl="intersection_4_3" linkIndex="2" dir="l" state="o"/>
    <connection from="road_4_5_3" to="road_4_4_2" fromLane="0" toLane="0" via=":intersection_4_4_0_0" tl="intersection_4_4" linkIndex="0" dir="r" state="O"/>
    <connection from="road_4_5_3" to="road_4_4_3" fromLane="1" toLane="1" via=":intersection_4_4_1_0" tl="intersection_4_4" linkIndex="1" dir="s" state="O"/>
    <connection from="road_4_5_3" to="road_4_4_0" fromLane="2" toLane="2" via=":intersection_4_4_2_0" tl="intersection_4_4" linkIndex="2" dir="l" state="o"/>
    <connection from="road_5_1_2" to="road_4_1_1" fromLane="0" toLane="0" via=":intersection_4_1_3_0" tl="intersection_4_1" linkIndex="3" dir="r" state="O"/>
    <connection from="road_5_1_2" to="road_4_1_2" fromLane="1" toLane="1" via=":intersection_4_1_4_0" tl="intersection_4_1" linkIndex="4" dir="s" state="o"/>
    <connection from="road_5_1_2" to="road_4_1_3" fromLane="2" toLane="2" via=":intersection_4_1_5_0" tl="intersection_4_1" linkIndex="5" dir="l" state="o"/>
    <connection from="road_5_2_2" to="road_4_2_1" fromLane="0" toLane="0" via=":intersection_4_2_3_0" tl="intersection_4_2" linkIndex="3" dir="r" state="O"/>
    <connection from="road_5_2_2" to="road_4_2_2" fromLane="1" toLane="1" via=":intersection_4_2_4_0" tl="intersection_4_2" linkIndex="4" dir="s" state="o"/>
    <connection from="road_5_2_2" to="road_4_2_3" fromLane="2" toLane="2" via=":intersection_4_2_5_0" tl="intersection_4_2" linkIndex="5" dir="l" state="o"/>
    <connection from="road_5_3_2" to="road_4_3_1" fromLane="0" toLane="0" via=":intersection_4_3_3_0" tl="intersection_4_3" linkIndex="3" dir="r" state="O"/>
    <connection from="road_5_3_2" to="road_4_3_2" fromLane="1" toLane="1" via=":intersection_4_3_4_0" tl="intersection_4_3" linkIndex="4" dir="s" state="o"/>
    <connection from="road_5_3_2" to="road_4_3_3" fromLane="2" toLane="2" via=":intersection_4_3_5_0" tl="intersection_4_3" linkIndex="5" dir="l" state="o"/>
    <connection from="road_5_4_2" to="road_4_4_1" fromLane="0" toLane="0" via=":intersection_4_4_3_0" tl="intersection_4_4" linkIndex="3" dir="r" state="O"/>
    <connection from="road_5_4_2" to="road_4_4_2" fromLane="1" toLane="1" via=":intersection_4_4_4_0" tl="intersection_4_4" linkIndex="4" dir="s" state="o"/>
    <connection from="road_5_4_2" to="road_4_4_3" fromLane="2" toLane="2" via=":intersection_4_4_5_0" tl="intersection_4_4" linkIndex="5" dir="l" state="o"/>

    <connection from=":intersection_1_1_0" to="road_1_1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_1_1" to="road_1_1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_1_2" to="road_1_1_0" fromLane="0" toLane="2" via=":intersection_1_1_12_0" dir="l" state="m"/>
    <connection from=":intersection_1_1_12" to="road_1_1_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_1_3" to="road_1_1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_1_4" to="road_1_1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_1_5" to="road_1_1_3" fromLane="0" toLane="2" via=":intersection_1_1_13_0" dir="l" state="m"/>
    <connection from=":intersection_1_1_13" to="road_1_1_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_1_6" to="road_1_1_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_1_7" to="road_1_1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_1_8" to="road_1_1_2" fromLane="0" toLane="2" via=":intersection_1_1_14_0" dir="l" state="m"/>
    <connection from=":intersection_1_1_14" to="road_1_1_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_1_9" to="road_1_1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_1_10" to="road_1_1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_1_11" to="road_1_1_1" fromLane="0" toLane="2" via=":intersection_1_1_15_0" dir="l" state="m"/>
    <connection from=":intersection_1_1_15" to="road_1_1_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_2_0" to="road_1_2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_2_1" to="road_1_2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_2_2" to="road_1_2_0" fromLane="0" toLane="2" via=":intersection_1_2_12_0" dir="l" state="m"/>
    <connection from=":intersection_1_2_12" to="road_1_2_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_2_3" to="road_1_2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_2_4" to="road_1_2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_2_5" to="road_1_2_3" fromLane="0" toLane="2" via=":intersection_1_2_13_0" dir="l" state="m"/>
    <connection from=":intersection_1_2_13" to="road_1_2_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_2_6" to="road_1_2_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_2_7" to="road_1_2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_2_8" to="road_1_2_2" fromLane="0" toLane="2" via=":intersection_1_2_14_0" dir="l" state="m"/>
    <connection from=":intersection_1_2_14" to="road_1_2_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_2_9" to="road_1_2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_2_10" to="road_1_2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_2_11" to="road_1_2_1" fromLane="0" toLane="2" via=":intersection_1_2_15_0" dir="l" state="m"/>
    <connection from=":intersection_1_2_15" to="road_1_2_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_3_0" to="road_1_3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_3_1" to="road_1_3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_3_2" to="road_1_3_0" fromLane="0" toLane="2" via=":intersection_1_3_12_0" dir="l" state="m"/>
    <connection from=":intersection_1_3_12" to="road_1_3_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_3_3" to="road_1_3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_3_4" to="road_1_3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_3_5" to="road_1_3_3" fromLane="0" toLane="2" via=":intersection_1_3_13_0" dir="l" state="m"/>
    <connection from=":intersection_1_3_13" to="road_1_3_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_3_6" to="road_1_3_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_3_7" to="road_1_3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_3_8" to="road_1_3_2" fromLane="0" toLane="2" via=":intersection_1_3_14_0" dir="l" state="m"/>
    <connection from=":intersection_1_3_14" to="road_1_3_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_3_9" to="road_1_3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_3_10" to="road_1_3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_3_11" to="road_1_3_1" fromLane="0" toLane="2" via=":intersection_1_3_15_0" dir="l" state="m"/>
    <connection from=":intersection_1_3_15" to="road_1_3_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_4_0" to="road_1_4_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_4_1" to="road_1_4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_4_2" to="road_1_4_0" fromLane="0" toLane="2" via=":intersection_1_4_12_0" dir="l" state="m"/>
    <connection from=":intersection_1_4_12" to="road_1_4_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_4_3" to="road_1_4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_4_4" to="road_1_4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_4_5" to="road_1_4_3" fromLane="0" toLane="2" via=":intersection_1_4_13_0" dir="l" state="m"/>
    <connection from=":intersection_1_4_13" to="road_1_4_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_4_6" to="road_1_4_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_4_7" to="road_1_4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_4_8" to="road_1_4_2" fromLane="0" toLane="2" via=":intersection_1_4_14_0" dir="l" state="m"/>
    <connection from=":intersection_1_4_14" to="road_1_4_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_1_4_9" to="road_1_4_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_1_4_10" to="road_1_4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_1_4_11" to="road_1_4_1" fromLane="0" toLane="2" via=":intersection_1_4_15_0" dir="l" state="m"/>
    <connection from=":intersection_1_4_15" to="road_1_4_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_1_0" to="road_2_1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_1_1" to="road_2_1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_1_2" to="road_2_1_0" fromLane="0" toLane="2" via=":intersection_2_1_12_0" dir="l" state="m"/>
    <connection from=":intersection_2_1_12" to="road_2_1_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_1_3" to="road_2_1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_1_4" to="road_2_1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_1_5" to="road_2_1_3" fromLane="0" toLane="2" via=":intersection_2_1_13_0" dir="l" state="m"/>
    <connection from=":intersection_2_1_13" to="road_2_1_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_1_6" to="road_2_1_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_1_7" to="road_2_1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_1_8" to="road_2_1_2" fromLane="0" toLane="2" via=":intersection_2_1_14_0" dir="l" state="m"/>
    <connection from=":intersection_2_1_14" to="road_2_1_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_1_9" to="road_2_1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_1_10" to="road_2_1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_1_11" to="road_2_1_1" fromLane="0" toLane="2" via=":intersection_2_1_15_0" dir="l" state="m"/>
    <connection from=":intersection_2_1_15" to="road_2_1_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_2_0" to="road_2_2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_2_1" to="road_2_2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_2_2" to="road_2_2_0" fromLane="0" toLane="2" via=":intersection_2_2_12_0" dir="l" state="m"/>
    <connection from=":intersection_2_2_12" to="road_2_2_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_2_3" to="road_2_2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_2_4" to="road_2_2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_2_5" to="road_2_2_3" fromLane="0" toLane="2" via=":intersection_2_2_13_0" dir="l" state="m"/>
    <connection from=":intersection_2_2_13" to="road_2_2_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_2_6" to="road_2_2_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_2_7" to="road_2_2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_2_8" to="road_2_2_2" fromLane="0" toLane="2" via=":intersection_2_2_14_0" dir="l" state="m"/>
    <connection from=":intersection_2_2_14" to="road_2_2_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_2_9" to="road_2_2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_2_10" to="road_2_2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_2_11" to="road_2_2_1" fromLane="0" toLane="2" via=":intersection_2_2_15_0" dir="l" state="m"/>
    <connection from=":intersection_2_2_15" to="road_2_2_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_3_0" to="road_2_3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_3_1" to="road_2_3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_3_2" to="road_2_3_0" fromLane="0" toLane="2" via=":intersection_2_3_12_0" dir="l" state="m"/>
    <connection from=":intersection_2_3_12" to="road_2_3_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_3_3" to="road_2_3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_3_4" to="road_2_3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_3_5" to="road_2_3_3" fromLane="0" toLane="2" via=":intersection_2_3_13_0" dir="l" state="m"/>
    <connection from=":intersection_2_3_13" to="road_2_3_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_3_6" to="road_2_3_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_3_7" to="road_2_3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_3_8" to="road_2_3_2" fromLane="0" toLane="2" via=":intersection_2_3_14_0" dir="l" state="m"/>
    <connection from=":intersection_2_3_14" to="road_2_3_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_3_9" to="road_2_3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_3_10" to="road_2_3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_3_11" to="road_2_3_1" fromLane="0" toLane="2" via=":intersection_2_3_15_0" dir="l" state="m"/>
    <connection from=":intersection_2_3_15" to="road_2_3_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_4_0" to="road_2_4_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_4_1" to="road_2_4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_4_2" to="road_2_4_0" fromLane="0" toLane="2" via=":intersection_2_4_12_0" dir="l" state="m"/>
    <connection from=":intersection_2_4_12" to="road_2_4_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_4_3" to="road_2_4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_4_4" to="road_2_4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_4_5" to="road_2_4_3" fromLane="0" toLane="2" via=":intersection_2_4_13_0" dir="l" state="m"/>
    <connection from=":intersection_2_4_13" to="road_2_4_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_4_6" to="road_2_4_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_4_7" to="road_2_4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_4_8" to="road_2_4_2" fromLane="0" toLane="2" via=":intersection_2_4_14_0" dir="l" state="m"/>
    <connection from=":intersection_2_4_14" to="road_2_4_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_2_4_9" to="road_2_4_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_2_4_10" to="road_2_4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_2_4_11" to="road_2_4_1" fromLane="0" toLane="2" via=":intersection_2_4_15_0" dir="l" state="m"/>
    <connection from=":intersection_2_4_15" to="road_2_4_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_1_0" to="road_3_1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_1_1" to="road_3_1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_1_2" to="road_3_1_0" fromLane="0" toLane="2" via=":intersection_3_1_12_0" dir="l" state="m"/>
    <connection from=":intersection_3_1_12" to="road_3_1_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_1_3" to="road_3_1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_1_4" to="road_3_1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_1_5" to="road_3_1_3" fromLane="0" toLane="2" via=":intersection_3_1_13_0" dir="l" state="m"/>
    <connection from=":intersection_3_1_13" to="road_3_1_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_1_6" to="road_3_1_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_1_7" to="road_3_1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_1_8" to="road_3_1_2" fromLane="0" toLane="2" via=":intersection_3_1_14_0" dir="l" state="m"/>
    <connection from=":intersection_3_1_14" to="road_3_1_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_1_9" to="road_3_1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_1_10" to="road_3_1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_1_11" to="road_3_1_1" fromLane="0" toLane="2" via=":intersection_3_1_15_0" dir="l" state="m"/>
    <connection from=":intersection_3_1_15" to="road_3_1_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_2_0" to="road_3_2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_2_1" to="road_3_2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_2_2" to="road_3_2_0" fromLane="0" toLane="2" via=":intersection_3_2_12_0" dir="l" state="m"/>
    <connection from=":intersection_3_2_12" to="road_3_2_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_2_3" to="road_3_2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_2_4" to="road_3_2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_2_5" to="road_3_2_3" fromLane="0" toLane="2" via=":intersection_3_2_13_0" dir="l" state="m"/>
    <connection from=":intersection_3_2_13" to="road_3_2_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_2_6" to="road_3_2_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_2_7" to="road_3_2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_2_8" to="road_3_2_2" fromLane="0" toLane="2" via=":intersection_3_2_14_0" dir="l" state="m"/>
    <connection from=":intersection_3_2_14" to="road_3_2_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_2_9" to="road_3_2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_2_10" to="road_3_2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_2_11" to="road_3_2_1" fromLane="0" toLane="2" via=":intersection_3_2_15_0" dir="l" state="m"/>
    <connection from=":intersection_3_2_15" to="road_3_2_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_3_0" to="road_3_3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_3_1" to="road_3_3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_3_2" to="road_3_3_0" fromLane="0" toLane="2" via=":intersection_3_3_12_0" dir="l" state="m"/>
    <connection from=":intersection_3_3_12" to="road_3_3_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_3_3" to="road_3_3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_3_4" to="road_3_3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_3_5" to="road_3_3_3" fromLane="0" toLane="2" via=":intersection_3_3_13_0" dir="l" state="m"/>
    <connection from=":intersection_3_3_13" to="road_3_3_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_3_6" to="road_3_3_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_3_7" to="road_3_3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_3_8" to="road_3_3_2" fromLane="0" toLane="2" via=":intersection_3_3_14_0" dir="l" state="m"/>
    <connection from=":intersection_3_3_14" to="road_3_3_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_3_9" to="road_3_3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_3_10" to="road_3_3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_3_11" to="road_3_3_1" fromLane="0" toLane="2" via=":intersection_3_3_15_0" dir="l" state="m"/>
    <connection from=":intersection_3_3_15" to="road_3_3_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_4_0" to="road_3_4_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_4_1" to="road_3_4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_4_2" to="road_3_4_0" fromLane="0" toLane="2" via=":intersection_3_4_12_0" dir="l" state="m"/>
    <connection from=":intersection_3_4_12" to="road_3_4_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_4_3" to="road_3_4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_4_4" to="road_3_4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_4_5" to="road_3_4_3" fromLane="0" toLane="2" via=":intersection_3_4_13_0" dir="l" state="m"/>
    <connection from=":intersection_3_4_13" to="road_3_4_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_4_6" to="road_3_4_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_4_7" to="road_3_4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_4_8" to="road_3_4_2" fromLane="0" toLane="2" via=":intersection_3_4_14_0" dir="l" state="m"/>
    <connection from=":intersection_3_4_14" to="road_3_4_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_3_4_9" to="road_3_4_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_3_4_10" to="road_3_4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_3_4_11" to="road_3_4_1" fromLane="0" toLane="2" via=":intersection_3_4_15_0" dir="l" state="m"/>
    <connection from=":intersection_3_4_15" to="road_3_4_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_1_0" to="road_4_1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_1_1" to="road_4_1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_1_2" to="road_4_1_0" fromLane="0" toLane="2" via=":intersection_4_1_12_0" dir="l" state="m"/>
    <connection from=":intersection_4_1_12" to="road_4_1_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_1_3" to="road_4_1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_1_4" to="road_4_1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_1_5" to="road_4_1_3" fromLane="0" toLane="2" via=":intersection_4_1_13_0" dir="l" state="m"/>
    <connection from=":intersection_4_1_13" to="road_4_1_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_1_6" to="road_4_1_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_1_7" to="road_4_1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_1_8" to="road_4_1_2" fromLane="0" toLane="2" via=":intersection_4_1_14_0" dir="l" state="m"/>
    <connection from=":intersection_4_1_14" to="road_4_1_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_1_9" to="road_4_1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_1_10" to="road_4_1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_1_11" to="road_4_1_1" fromLane="0" toLane="2" via=":intersection_4_1_15_0" dir="l" state="m"/>
    <connection from=":intersection_4_1_15" to="road_4_1_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_2_0" to="road_4_2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_2_1" to="road_4_2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_2_2" to="road_4_2_0" fromLane="0" toLane="2" via=":intersection_4_2_12_0" dir="l" state="m"/>
    <connection from=":intersection_4_2_12" to="road_4_2_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_2_3" to="road_4_2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_2_4" to="road_4_2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_2_5" to="road_4_2_3" fromLane="0" toLane="2" via=":intersection_4_2_13_0" dir="l" state="m"/>
    <connection from=":intersection_4_2_13" to="road_4_2_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_2_6" to="road_4_2_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_2_7" to="road_4_2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_2_8" to="road_4_2_2" fromLane="0" toLane="2" via=":intersection_4_2_14_0" dir="l" state="m"/>
    <connection from=":intersection_4_2_14" to="road_4_2_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_2_9" to="road_4_2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_2_10" to="road_4_2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_2_11" to="road_4_2_1" fromLane="0" toLane="2" via=":intersection_4_2_15_0" dir="l" state="m"/>
    <connection from=":intersection_4_2_15" to="road_4_2_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_3_0" to="road_4_3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_3_1" to="road_4_3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_3_2" to="road_4_3_0" fromLane="0" toLane="2" via=":intersection_4_3_12_0" dir="l" state="m"/>
    <connection from=":intersection_4_3_12" to="road_4_3_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_3_3" to="road_4_3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_3_4" to="road_4_3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_3_5" to="road_4_3_3" fromLane="0" toLane="2" via=":intersection_4_3_13_0" dir="l" state="m"/>
    <connection from=":intersection_4_3_13" to="road_4_3_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_3_6" to="road_4_3_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_3_7" to="road_4_3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_3_8" to="road_4_3_2" fromLane="0" toLane="2" via=":intersection_4_3_14_0" dir="l" state="m"/>
    <connection from=":intersection_4_3_14" to="road_4_3_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_3_9" to="road_4_3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_3_10" to="road_4_3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_3_11" to="road_4_3_1" fromLane="0" toLane="2" via=":intersection_4_3_15_0" dir="l" state="m"/>
    <connection from=":intersection_4_3_15" to="road_4_3_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_4_0" to="road_4_4_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_4_1" to="road_4_4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_4_2" to="road_4_4_0" fromLane="0" toLane="2" via=":intersection_4_4_12_0" dir="l" state="m"/>
    <connection from=":intersection_4_4_12" to="road_4_4_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_4_3" to="road_4_4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_4_4" to="road_4_4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_4_5" to="road_4_4_3" fromLane="0" toLane="2" via=":intersection_4_4_13_0" dir="l" state="m"/>
    <connection from=":intersection_4_4_13" to="road_4_4_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_4_6" to="road_4_4_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_4_7" to="road_4_4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_4_8" to="road_4_4_2" fromLane="0" toLane="2" via=":intersection_4_4_14_0" dir="l" state="m"/>
    <connection from=":intersection_4_4_14" to="road_4_4_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":intersection_4_4_9" to="road_4_4_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":intersection_4_4_10" to="road_4_4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":intersection_4_4_11" to="road_4_4_1" fromLane="0" toLane="2" via=":intersection_4_4_15_0" dir="l" state="m"/>
    <connection from=":intersection_4_4_15" to="road_4_4_1" fromLane="0" toLane="2" dir="l" state="M"/>

</net>
