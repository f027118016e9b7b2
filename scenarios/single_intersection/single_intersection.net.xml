<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T07:06:06.330955+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmp246rzaig/single_intersection.nod.xml"/>
        <edge-files value="/tmp/tmp246rzaig/single_intersection.edg.xml"/>
        <connection-files value="/tmp/tmp246rzaig/single_intersection.con.xml"/>
    </input>

    <output>
        <precision value="3"/>
        <output-file value="/work/main/scenarios/single_intersection/single_intersection.net.xml"/>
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

    <location netOffset="0.000,0.000" convBoundary="0.000,0.000,600.000,600.000" origBoundary="0.000,0.000,600.000,600.000" projParameter="!"/>

    <edge id=":intersection_1_1_0" function="internal">
        <lane id=":intersection_1_1_0_0" index="0" speed="6.794" length="9.677" width="4.000" shape="290.000,316.000 289.625,313.375 288.500,311.500 286.625,310.375 284.000,310.000"/>
    </edge>
    <edge id=":intersection_1_1_1" function="internal">
        <lane id=":intersection_1_1_1_0" index="0" speed="11.111" length="32.000" width="4.000" shape="294.000,316.000 294.000,284.000"/>
    </edge>
    <edge id=":intersection_1_1_2" function="internal">
        <lane id=":intersection_1_1_2_0" index="0" speed="11.111" length="14.911" width="4.000" shape="298.000,316.000 299.125,308.125 302.500,302.500 302.839,302.296"/>
    </edge>
    <edge id=":intersection_1_1_12" function="internal">
        <lane id=":intersection_1_1_12_0" index="0" speed="11.111" length="14.119" width="4.000" shape="302.839,302.296 308.125,299.125 316.000,298.000"/>
    </edge>
    <edge id=":intersection_1_1_3" function="internal">
        <lane id=":intersection_1_1_3_0" index="0" speed="6.794" length="9.677" width="4.000" shape="316.000,310.000 313.375,310.375 311.500,311.500 310.375,313.375 310.000,316.000"/>
    </edge>
    <edge id=":intersection_1_1_4" function="internal">
        <lane id=":intersection_1_1_4_0" index="0" speed="11.111" length="32.000" width="4.000" shape="316.000,306.000 284.000,306.000"/>
    </edge>
    <edge id=":intersection_1_1_5" function="internal">
        <lane id=":intersection_1_1_5_0" index="0" speed="11.111" length="14.911" width="4.000" shape="316.000,302.000 308.125,300.875 302.500,297.500 302.296,297.161"/>
    </edge>
    <edge id=":intersection_1_1_13" function="internal">
        <lane id=":intersection_1_1_13_0" index="0" speed="11.111" length="14.119" width="4.000" shape="302.296,297.161 299.125,291.875 298.000,284.000"/>
    </edge>
    <edge id=":intersection_1_1_6" function="internal">
        <lane id=":intersection_1_1_6_0" index="0" speed="6.794" length="9.677" width="4.000" shape="310.000,284.000 310.375,286.625 311.500,288.500 313.375,289.625 316.000,290.000"/>
    </edge>
    <edge id=":intersection_1_1_7" function="internal">
        <lane id=":intersection_1_1_7_0" index="0" speed="11.111" length="32.000" width="4.000" shape="306.000,284.000 306.000,316.000"/>
    </edge>
    <edge id=":intersection_1_1_8" function="internal">
        <lane id=":intersection_1_1_8_0" index="0" speed="11.111" length="14.911" width="4.000" shape="302.000,284.000 300.875,291.875 297.500,297.500 297.161,297.704"/>
    </edge>
    <edge id=":intersection_1_1_14" function="internal">
        <lane id=":intersection_1_1_14_0" index="0" speed="11.111" length="14.119" width="4.000" shape="297.161,297.704 291.875,300.875 284.000,302.000"/>
    </edge>
    <edge id=":intersection_1_1_9" function="internal">
        <lane id=":intersection_1_1_9_0" index="0" speed="6.794" length="9.677" width="4.000" shape="284.000,290.000 286.625,289.625 288.500,288.500 289.625,286.625 290.000,284.000"/>
    </edge>
    <edge id=":intersection_1_1_10" function="internal">
        <lane id=":intersection_1_1_10_0" index="0" speed="11.111" length="32.000" width="4.000" shape="284.000,294.000 316.000,294.000"/>
    </edge>
    <edge id=":intersection_1_1_11" function="internal">
        <lane id=":intersection_1_1_11_0" index="0" speed="11.111" length="14.911" width="4.000" shape="284.000,298.000 291.875,299.125 297.500,302.500 297.704,302.839"/>
    </edge>
    <edge id=":intersection_1_1_15" function="internal">
        <lane id=":intersection_1_1_15_0" index="0" speed="11.111" length="14.119" width="4.000" shape="297.704,302.839 300.875,308.125 302.000,316.000"/>
    </edge>

    <edge id="road_0_1_0" from="intersection_0_1" to="intersection_1_1" priority="-1">
        <lane id="road_0_1_0_0" index="0" speed="11.111" length="284.000" width="4.000" shape="0.000,290.000 284.000,290.000"/>
        <lane id="road_0_1_0_1" index="1" speed="11.111" length="284.000" width="4.000" shape="0.000,294.000 284.000,294.000"/>
        <lane id="road_0_1_0_2" index="2" speed="11.111" length="284.000" width="4.000" shape="0.000,298.000 284.000,298.000"/>
    </edge>
    <edge id="road_1_0_1" from="intersection_1_0" to="intersection_1_1" priority="-1">
        <lane id="road_1_0_1_0" index="0" speed="11.111" length="284.000" width="4.000" shape="310.000,0.000 310.000,284.000"/>
        <lane id="road_1_0_1_1" index="1" speed="11.111" length="284.000" width="4.000" shape="306.000,0.000 306.000,284.000"/>
        <lane id="road_1_0_1_2" index="2" speed="11.111" length="284.000" width="4.000" shape="302.000,0.000 302.000,284.000"/>
    </edge>
    <edge id="road_1_1_0" from="intersection_1_1" to="intersection_2_1" priority="-1">
        <lane id="road_1_1_0_0" index="0" speed="11.111" length="284.000" width="4.000" shape="316.000,290.000 600.000,290.000"/>
        <lane id="road_1_1_0_1" index="1" speed="11.111" length="284.000" width="4.000" shape="316.000,294.000 600.000,294.000"/>
        <lane id="road_1_1_0_2" index="2" speed="11.111" length="284.000" width="4.000" shape="316.000,298.000 600.000,298.000"/>
    </edge>
    <edge id="road_1_1_1" from="intersection_1_1" to="intersection_1_2" priority="-1">
        <lane id="road_1_1_1_0" index="0" speed="11.111" length="284.000" width="4.000" shape="310.000,316.000 310.000,600.000"/>
        <lane id="road_1_1_1_1" index="1" speed="11.111" length="284.000" width="4.000" shape="306.000,316.000 306.000,600.000"/>
        <lane id="road_1_1_1_2" index="2" speed="11.111" length="284.000" width="4.000" shape="302.000,316.000 302.000,600.000"/>
    </edge>
    <edge id="road_1_1_2" from="intersection_1_1" to="intersection_0_1" priority="-1">
        <lane id="road_1_1_2_0" index="0" speed="11.111" length="284.000" width="4.000" shape="284.000,310.000 0.000,310.000"/>
        <lane id="road_1_1_2_1" index="1" speed="11.111" length="284.000" width="4.000" shape="284.000,306.000 0.000,306.000"/>
        <lane id="road_1_1_2_2" index="2" speed="11.111" length="284.000" width="4.000" shape="284.000,302.000 0.000,302.000"/>
    </edge>
    <edge id="road_1_1_3" from="intersection_1_1" to="intersection_1_0" priority="-1">
        <lane id="road_1_1_3_0" index="0" speed="11.111" length="284.000" width="4.000" shape="290.000,284.000 290.000,0.000"/>
        <lane id="road_1_1_3_1" index="1" speed="11.111" length="284.000" width="4.000" shape="294.000,284.000 294.000,0.000"/>
        <lane id="road_1_1_3_2" index="2" speed="11.111" length="284.000" width="4.000" shape="298.000,284.000 298.000,0.000"/>
    </edge>
    <edge id="road_1_2_3" from="intersection_1_2" to="intersection_1_1" priority="-1">
        <lane id="road_1_2_3_0" index="0" speed="11.111" length="284.000" width="4.000" shape="290.000,600.000 290.000,316.000"/>
        <lane id="road_1_2_3_1" index="1" speed="11.111" length="284.000" width="4.000" shape="294.000,600.000 294.000,316.000"/>
        <lane id="road_1_2_3_2" index="2" speed="11.111" length="284.000" width="4.000" shape="298.000,600.000 298.000,316.000"/>
    </edge>
    <edge id="road_2_1_2" from="intersection_2_1" to="intersection_1_1" priority="-1">
        <lane id="road_2_1_2_0" index="0" speed="11.111" length="284.000" width="4.000" shape="600.000,310.000 316.000,310.000"/>
        <lane id="road_2_1_2_1" index="1" speed="11.111" length="284.000" width="4.000" shape="600.000,306.000 316.000,306.000"/>
        <lane id="road_2_1_2_2" index="2" speed="11.111" length="284.000" width="4.000" shape="600.000,302.000 316.000,302.000"/>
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

    <junction id="intersection_0_1" type="dead_end" x="0.000" y="300.000" incLanes="road_1_1_2_0 road_1_1_2_1 road_1_1_2_2" intLanes="" shape="0.000,300.000 0.000,312.000 0.000,300.000"/>
    <junction id="intersection_1_0" type="dead_end" x="300.000" y="0.000" incLanes="road_1_1_3_0 road_1_1_3_1 road_1_1_3_2" intLanes="" shape="300.000,0.000 288.000,0.000 300.000,0.000"/>
    <junction id="intersection_1_1" type="traffic_light" x="300.000" y="300.000" incLanes="road_1_2_3_0 road_1_2_3_1 road_1_2_3_2 road_2_1_2_0 road_2_1_2_1 road_2_1_2_2 road_1_0_1_0 road_1_0_1_1 road_1_0_1_2 road_0_1_0_0 road_0_1_0_1 road_0_1_0_2" intLanes=":intersection_1_1_0_0 :intersection_1_1_1_0 :intersection_1_1_12_0 :intersection_1_1_3_0 :intersection_1_1_4_0 :intersection_1_1_13_0 :intersection_1_1_6_0 :intersection_1_1_7_0 :intersection_1_1_14_0 :intersection_1_1_9_0 :intersection_1_1_10_0 :intersection_1_1_15_0" shape="288.000,316.000 312.000,316.000 312.444,313.778 313.000,313.000 313.778,312.444 314.778,312.111 316.000,312.000 316.000,288.000 313.778,287.556 313.000,287.000 312.444,286.222 312.111,285.222 312.000,284.000 288.000,284.000 287.556,286.222 287.000,287.000 286.222,287.556 285.222,287.889 284.000,288.000 284.000,312.000 286.222,312.444 287.000,313.000 287.556,313.778 287.889,314.778">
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
    <junction id="intersection_1_2" type="dead_end" x="300.000" y="600.000" incLanes="road_1_1_1_0 road_1_1_1_1 road_1_1_1_2" intLanes="" shape="300.000,600.000 312.000,600.000 300.000,600.000"/>
    <junction id="intersection_2_1" type="dead_end" x="600.000" y="300.000" incLanes="road_1_1_0_0 road_1_1_0_1 road_1_1_0_2" intLanes="" shape="600.000,300.000 600.000,288.000 600.000,300.000"/>

    <junction id=":intersection_1_1_12_0" type="internal" x="302.839" y="302.296" incLanes=":intersection_1_1_2_0 road_1_0_1_1" intLanes=":intersection_1_1_4_0 :intersection_1_1_5_0 :intersection_1_1_7_0 :intersection_1_1_11_0"/>
    <junction id=":intersection_1_1_13_0" type="internal" x="302.296" y="297.161" incLanes=":intersection_1_1_5_0 road_0_1_0_1" intLanes=":intersection_1_1_2_0 :intersection_1_1_7_0 :intersection_1_1_8_0 :intersection_1_1_10_0"/>
    <junction id=":intersection_1_1_14_0" type="internal" x="297.161" y="297.704" incLanes=":intersection_1_1_8_0 road_1_2_3_1" intLanes=":intersection_1_1_1_0 :intersection_1_1_5_0 :intersection_1_1_10_0 :intersection_1_1_11_0"/>
    <junction id=":intersection_1_1_15_0" type="internal" x="297.704" y="302.839" incLanes=":intersection_1_1_11_0 road_2_1_2_1" intLanes=":intersection_1_1_1_0 :intersection_1_1_2_0 :intersection_1_1_4_0 :intersection_1_1_8_0"/>

    <connection from="road_0_1_0" to="road_1_1_3" fromLane="0" toLane="0" via=":intersection_1_1_9_0" tl="intersection_1_1" linkIndex="9" dir="r" state="O"/>
    <connection from="road_0_1_0" to="road_1_1_0" fromLane="1" toLane="1" via=":intersection_1_1_10_0" tl="intersection_1_1" linkIndex="10" dir="s" state="o"/>
    <connection from="road_0_1_0" to="road_1_1_1" fromLane="2" toLane="2" via=":intersection_1_1_11_0" tl="intersection_1_1" linkIndex="11" dir="l" state="o"/>
    <connection from="road_1_0_1" to="road_1_1_0" fromLane="0" toLane="0" via=":intersection_1_1_6_0" tl="intersection_1_1" linkIndex="6" dir="r" state="O"/>
    <connection from="road_1_0_1" to="road_1_1_1" fromLane="1" toLane="1" via=":intersection_1_1_7_0" tl="intersection_1_1" linkIndex="7" dir="s" state="O"/>
    <connection from="road_1_0_1" to="road_1_1_2" fromLane="2" toLane="2" via=":intersection_1_1_8_0" tl="intersection_1_1" linkIndex="8" dir="l" state="o"/>
    <connection from="road_1_2_3" to="road_1_1_2" fromLane="0" toLane="0" via=":intersection_1_1_0_0" tl="intersection_1_1" linkIndex="0" dir="r" state="O"/>
    <connection from="road_1_2_3" to="road_1_1_3" fromLane="1" toLane="1" via=":intersection_1_1_1_0" tl="intersection_1_1" linkIndex="1" dir="s" state="O"/>
    <connection from="road_1_2_3" to="road_1_1_0" fromLane="2" toLane="2" via=":intersection_1_1_2_0" tl="intersection_1_1" linkIndex="2" dir="l" state="o"/>
    <connection from="road_2_1_2" to="road_1_1_1" fromLane="0" toLane="0" via=":intersection_1_1_3_0" tl="intersection_1_1" linkIndex="3" dir="r" state="O"/>
    <connection from="road_2_1_2" to="road_1_1_2" fromLane="1" toLane="1" via=":intersection_1_1_4_0" tl="intersection_1_1" linkIndex="4" dir="s" state="o"/>
    <connection from="road_2_1_2" to="road_1_1_3" fromLane="2" toLane="2" via=":intersection_1_1_5_0" tl="intersection_1_1" linkIndex="5" dir="l" state="o"/>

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

</net>
