<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:20.609042+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="3"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="247.7"/>
    </spider_network>

    <output>
        <output-file value="10.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="30"/>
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

    <location netOffset="123.85,214.51" convBoundary="0.00,0.00,371.55,429.03" origBoundary="-123.85,-214.51,247.70,214.51" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.75" length="5.88" shape="128.01,216.11 126.49,216.29 125.18,216.81 124.07,217.69 123.16,218.91"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.31" length="9.24" shape="128.01,216.11 125.63,215.84 123.56,215.01 121.81,213.64 120.39,211.71"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="6.75" length="5.88" shape="123.16,210.11 124.07,211.33 125.18,212.21 126.49,212.73 128.01,212.91"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="8.31" length="9.24" shape="123.16,210.11 124.11,212.31 124.43,214.51 124.11,216.71 123.16,218.91"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.75" length="5.88" shape="120.39,217.31 120.99,215.91 121.19,214.51 120.99,213.11 120.39,211.71"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.31" length="9.24" shape="120.39,217.31 121.81,215.39 123.56,214.01 125.63,213.19 128.01,212.91"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="9.00" length="25.54" shape="358.54,205.15 364.62,209.83 366.65,214.51 364.62,219.19 358.54,223.87"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="6.36" length="3.77" shape="358.54,205.15 361.06,207.96"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.36" length="11.65" shape="361.06,207.96 361.27,208.19 361.48,211.81 359.49,214.84 355.61,216.11"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="5.53" length="11.20" shape="355.61,212.91 359.43,212.60 360.93,211.66 360.10,210.11 356.94,207.92"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.36" length="15.42" shape="355.61,212.91 359.49,214.18 361.49,217.21 361.27,220.83 358.54,223.87"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="5.53" length="11.20" shape="356.94,221.10 360.10,218.91 360.93,217.36 359.43,216.42 355.61,216.11"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="7.64" length="17.97" shape="356.94,221.10 361.22,217.80 362.65,214.51 361.22,211.22 356.94,207.92"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="9.00" length="25.54" shape="14.61,422.44 7.52,425.37 2.45,424.78 -0.59,420.69 -1.60,413.09"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="6.36" length="3.77" shape="14.61,422.44 10.92,423.22"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.36" length="11.65" shape="10.92,423.22 10.61,423.29 7.37,421.66 5.74,418.42 6.59,414.42"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="5.53" length="11.20" shape="9.36,416.02 7.72,419.49 7.78,421.25 9.54,421.31 13.01,419.67"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.36" length="15.42" shape="9.36,416.02 6.32,418.75 2.70,418.96 -0.33,416.97 -1.60,413.09"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="5.53" length="11.20" shape="1.60,413.09 1.91,416.91 2.85,418.41 4.40,417.58 6.59,414.42"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="7.64" length="17.97" shape="1.60,413.09 2.31,418.44 4.45,421.32 8.02,421.73 13.01,419.67"/>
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
        <lane id="A1B1_0" index="0" speed="13.89" length="227.60" shape="128.01,212.91 355.61,212.91"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="13.89" length="227.60" shape="123.16,218.91 9.36,416.02"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="13.89" length="227.60" shape="120.39,211.71 6.59,14.61"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="227.60" shape="355.61,216.11 128.01,216.11"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="397.15" shape="358.54,223.87 14.61,422.44"/>
    </edge>
    <edge id="B1B3" from="B1" to="B3" priority="-1">
        <lane id="B1B3_0" index="0" speed="13.89" length="397.14" shape="356.94,207.92 13.01,9.36"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="13.89" length="227.60" shape="6.59,414.42 120.39,217.31"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="397.15" shape="13.01,419.67 356.94,221.10"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="397.14" shape="-1.60,413.09 -1.60,15.94"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="13.89" length="227.60" shape="9.36,13.01 123.16,210.11"/>
    </edge>
    <edge id="B3B1" from="B3" to="B1" priority="-1">
        <lane id="B3B1_0" index="0" speed="13.89" length="397.14" shape="14.61,6.59 358.54,205.15"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="397.14" shape="1.60,15.94 1.60,413.09"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="30" state="GGrrrr"/>
        <phase duration="3"  state="yyrrrr"/>
        <phase duration="30" state="rrGGrr"/>
        <phase duration="3"  state="rryyrr"/>
        <phase duration="30" state="rrrrGG"/>
        <phase duration="3"  state="rrrryy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="123.85" y="214.51" incLanes="B1A1_0 B3A1_0 B2A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0" shape="128.01,217.71 128.01,211.31 126.60,211.09 125.99,210.81 125.44,210.42 124.96,209.92 124.54,209.31 119.00,212.51 119.51,213.84 119.58,214.51 119.51,215.18 119.32,215.84 119.00,216.51 124.54,219.71 125.44,218.60 125.99,218.21 126.60,217.93 127.27,217.77">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="371.55" y="214.51" incLanes="B3B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_6_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0" shape="359.34,203.77 356.14,209.31 355.61,211.31 355.61,217.71 356.14,219.71 359.34,225.25 364.51,221.67 367.61,218.09 368.65,214.51 367.61,210.93 364.51,207.35">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="0.00" y="429.03" incLanes="B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_6_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0" shape="15.41,423.83 12.21,418.29 10.74,416.82 5.20,413.62 3.20,413.09 -3.20,413.09 -2.68,419.35 -1.13,423.83 1.45,426.52 5.07,427.41 9.72,426.52">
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

    <junction id=":B1_6_0" type="internal" x="361.06" y="207.96" incLanes=":B1_1_0 B2B1_0" intLanes=":B1_3_0 :B1_4_0 :B1_5_0"/>
    <junction id=":B2_6_0" type="internal" x="10.92" y="423.22" incLanes=":B2_1_0 B3B2_0" intLanes=":B2_3_0 :B2_4_0 :B2_5_0"/>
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
