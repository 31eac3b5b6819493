<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:19.025671+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="3"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="336.1"/>
    </spider_network>

    <output>
        <output-file value="03.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="11.11"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="29"/>
        <tls.yellow.time value="3"/>
        <tls.default-type value="static"/>
        <tls.layout value="incoming"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="168.05,291.07" convBoundary="0.00,0.00,504.15,582.14" origBoundary="-168.05,-291.07,336.10,291.07" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.75" length="5.88" shape="172.21,292.67 170.69,292.85 169.38,293.37 168.27,294.25 167.36,295.47"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.31" length="9.24" shape="172.21,292.67 169.83,292.39 167.76,291.57 166.01,290.19 164.59,288.27"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="6.75" length="5.88" shape="167.36,286.67 168.27,287.89 169.38,288.77 170.69,289.29 172.21,289.47"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="8.31" length="9.24" shape="167.36,286.67 168.31,288.87 168.63,291.07 168.31,293.27 167.36,295.47"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.75" length="5.88" shape="164.59,293.87 165.19,292.47 165.39,291.07 165.19,289.67 164.59,288.27"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.31" length="9.24" shape="164.59,293.87 166.01,291.95 167.76,290.57 169.83,289.75 172.21,289.47"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="9.00" length="25.54" shape="491.14,281.71 497.22,286.39 499.25,291.07 497.22,295.75 491.14,300.43"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="6.36" length="3.77" shape="491.14,281.71 493.66,284.52"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.36" length="11.65" shape="493.66,284.52 493.87,284.75 494.09,288.37 492.09,291.40 488.21,292.67"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="5.53" length="11.20" shape="488.21,289.47 492.03,289.16 493.53,288.22 492.70,286.67 489.54,284.48"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.36" length="15.42" shape="488.21,289.47 492.09,290.74 494.09,293.77 493.87,297.39 491.14,300.43"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="5.53" length="11.20" shape="489.54,297.66 492.70,295.47 493.53,293.92 492.03,292.98 488.21,292.67"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="7.64" length="17.97" shape="489.54,297.66 493.82,294.36 495.25,291.07 493.82,287.78 489.54,284.48"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="9.00" length="25.54" shape="14.61,575.55 7.52,578.48 2.45,577.89 -0.59,573.80 -1.60,566.20"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="6.36" length="3.77" shape="14.61,575.55 10.92,576.33"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.36" length="11.65" shape="10.92,576.33 10.61,576.40 7.37,574.77 5.74,571.53 6.59,567.53"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="5.53" length="11.20" shape="9.36,569.13 7.72,572.60 7.78,574.36 9.54,574.42 13.01,572.78"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.36" length="15.42" shape="9.36,569.13 6.32,571.86 2.70,572.08 -0.33,570.08 -1.60,566.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="5.53" length="11.20" shape="1.60,566.20 1.91,570.02 2.85,571.52 4.40,570.69 6.59,567.53"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="7.64" length="17.97" shape="1.60,566.20 2.31,571.55 4.45,574.43 8.02,574.84 13.01,572.78"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="9.00" length="25.54" shape="-1.60,15.94 -0.59,8.34 2.45,4.25 7.52,3.66 14.61,6.59"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="6.36" length="3.77" shape="-1.60,15.94 -0.43,12.36"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="6.36" length="11.65" shape="-0.43,12.36 -0.33,12.06 2.70,10.06 6.32,10.28 9.36,13.01"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="5.53" length="11.20" shape="6.59,14.61 4.40,11.45 2.85,10.62 1.91,12.12 1.60,15.94"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.36" length="15.42" shape="6.59,14.61 5.74,10.61 7.37,7.37 10.61,5.74 14.61,6.59"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="5.53" length="11.20" shape="13.01,9.36 9.54,7.72 7.78,7.78 7.72,9.54 9.36,13.01"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="7.64" length="17.97" shape="13.01,9.36 8.02,7.30 4.45,7.71 2.31,10.59 1.60,15.94"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="11.11" length="316.00" shape="172.21,289.47 488.21,289.47"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="11.11" length="316.00" shape="167.36,295.47 9.36,569.13"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="11.11" length="316.00" shape="164.59,288.27 6.59,14.61"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="11.11" length="316.00" shape="488.21,292.67 172.21,292.67"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="11.11" length="550.26" shape="491.14,300.43 14.61,575.55"/>
    </edge>
    <edge id="B1B3" from="B1" to="B3" priority="-1">
        <lane id="B1B3_0" index="0" speed="11.11" length="550.26" shape="489.54,284.48 13.01,9.36"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="11.11" length="316.00" shape="6.59,567.53 164.59,293.87"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="11.11" length="550.26" shape="13.01,572.78 489.54,297.66"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="11.11" length="550.25" shape="-1.60,566.20 -1.60,15.94"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="11.11" length="316.00" shape="9.36,13.01 167.36,286.67"/>
    </edge>
    <edge id="B3B1" from="B3" to="B1" priority="-1">
        <lane id="B3B1_0" index="0" speed="11.11" length="550.26" shape="14.61,6.59 491.14,281.71"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="11.11" length="550.25" shape="1.60,15.94 1.60,566.20"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="29" state="GGrrrr"/>
        <phase duration="3"  state="yyrrrr"/>
        <phase duration="29" state="rrGGrr"/>
        <phase duration="3"  state="rryyrr"/>
        <phase duration="29" state="rrrrGG"/>
        <phase duration="3"  state="rrrryy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="168.05" y="291.07" incLanes="B1A1_0 B3A1_0 B2A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0" shape="172.21,294.27 172.21,287.87 170.80,287.65 170.19,287.37 169.64,286.98 169.16,286.48 168.74,285.87 163.20,289.07 163.71,290.40 163.78,291.07 163.71,291.74 163.52,292.40 163.20,293.07 168.74,296.27 169.64,295.16 170.19,294.77 170.80,294.49 171.47,294.33">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="504.15" y="291.07" incLanes="B3B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_6_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0" shape="491.94,280.33 488.74,285.87 488.21,287.87 488.21,294.27 488.74,296.27 491.94,301.81 497.11,298.23 500.21,294.65 501.25,291.07 500.21,287.49 497.11,283.91">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="0.00" y="582.14" incLanes="B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_6_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0" shape="15.41,576.94 12.21,571.40 10.74,569.93 5.20,566.73 3.20,566.20 -3.20,566.20 -2.68,572.46 -1.13,576.94 1.45,579.63 5.07,580.52 9.72,579.63">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="0.00" incLanes="B2B3_0 A1B3_0 B1B3_0" intLanes=":B3_0_0 :B3_6_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0" shape="-3.20,15.94 3.20,15.94 5.20,15.41 10.74,12.21 12.21,10.74 15.41,5.20 9.72,2.51 5.07,1.62 1.45,2.51 -1.13,5.20 -2.68,9.68">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>

    <junction id=":B1_6_0" type="internal" x="493.66" y="284.52" incLanes=":B1_1_0 B2B1_0" intLanes=":B1_3_0 :B1_4_0 :B1_5_0"/>
    <junction id=":B2_6_0" type="internal" x="10.92" y="576.33" incLanes=":B2_1_0 B3B2_0" intLanes=":B2_3_0 :B2_4_0 :B2_5_0"/>
    <junction id=":B3_6_0" type="internal" x="-0.43" y="12.36" incLanes=":B3_1_0 B1B3_0" intLanes=":B3_3_0 :B3_4_0 :B3_5_0"/>

    <connection from="A1B1" to="B1B3" fromLane="0" toLane="0" via=":B1_2_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_2_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_2_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3B1" fromLane="0" toLane="0" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="l" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="l" state="M"/>
    <connection from="B1B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" dir="l" state="m"/>
    <connection from="B1B3" to="B3A1" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="M"/>
    <connection from="B1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_5_0" dir="r" state="M"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B3" fromLane="0" toLane="0" via=":B1_5_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3B1" fromLane="0" toLane="0" via=":B3_0_0" dir="l" state="M"/>
    <connection from="B2B3" to="B3A1" fromLane="0" toLane="0" via=":B3_1_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="r" state="O"/>
    <connection from="B3A1" to="A1B2" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="l" state="M"/>
    <connection from="B3B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="M"/>

    <connection from=":A1_0" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_3" to="A1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" via=":B1_6_0" dir="l" state="m"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_2" to="B1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" via=":B2_6_0" dir="l" state="m"/>
    <connection from=":B2_6" to="B2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_4" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_0" to="B3B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_1" to="B3A1" fromLane="0" toLane="0" via=":B3_6_0" dir="l" state="m"/>
    <connection from=":B3_6" to="B3A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_3" to="B3B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_4" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
