<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:21.692375+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="3"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="202.6"/>
    </spider_network>

    <output>
        <output-file value="13.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="16.67"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="27"/>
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

    <location netOffset="101.30,175.46" convBoundary="0.00,0.00,303.90,350.91" origBoundary="-101.30,-175.46,202.60,175.46" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.75" length="5.88" shape="105.46,177.06 103.94,177.24 102.63,177.76 101.52,178.64 100.61,179.86"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.31" length="9.24" shape="105.46,177.06 103.08,176.78 101.01,175.96 99.26,174.58 97.84,172.66"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="6.75" length="5.88" shape="100.61,171.06 101.52,172.28 102.63,173.16 103.94,173.68 105.46,173.86"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="8.31" length="9.24" shape="100.61,171.06 101.56,173.26 101.88,175.46 101.56,177.66 100.61,179.86"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.75" length="5.88" shape="97.84,178.26 98.44,176.86 98.64,175.46 98.44,174.06 97.84,172.66"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.31" length="9.24" shape="97.84,178.26 99.26,176.33 101.01,174.96 103.08,174.13 105.46,173.86"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="9.00" length="25.54" shape="290.89,166.10 296.97,170.78 299.00,175.46 296.97,180.14 290.89,184.82"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="6.36" length="3.77" shape="290.89,166.10 293.41,168.91"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.36" length="11.65" shape="293.41,168.91 293.62,169.14 293.84,172.76 291.84,175.79 287.96,177.06"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="5.53" length="11.20" shape="287.96,173.86 291.78,173.55 293.28,172.61 292.45,171.06 289.29,168.87"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.36" length="15.42" shape="287.96,173.86 291.84,175.13 293.83,178.16 293.62,181.78 290.89,184.82"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="5.53" length="11.20" shape="289.29,182.05 292.45,179.86 293.28,178.31 291.78,177.37 287.96,177.06"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="7.64" length="17.97" shape="289.29,182.05 293.57,178.75 295.00,175.46 293.57,172.17 289.29,168.87"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="9.00" length="25.54" shape="14.61,344.32 7.52,347.25 2.45,346.66 -0.59,342.57 -1.60,334.97"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="6.36" length="3.77" shape="14.61,344.32 10.92,345.10"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.36" length="11.65" shape="10.92,345.10 10.61,345.17 7.37,343.54 5.74,340.30 6.59,336.30"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="5.53" length="11.20" shape="9.36,337.90 7.72,341.37 7.78,343.13 9.54,343.19 13.01,341.55"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.36" length="15.42" shape="9.36,337.90 6.32,340.63 2.70,340.85 -0.33,338.85 -1.60,334.97"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="5.53" length="11.20" shape="1.60,334.97 1.91,338.79 2.85,340.29 4.40,339.46 6.59,336.30"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="7.64" length="17.97" shape="1.60,334.97 2.31,340.32 4.45,343.20 8.02,343.61 13.01,341.55"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="9.00" length="25.54" shape="-1.60,15.94 -0.59,8.34 2.45,4.25 7.52,3.66 14.61,6.59"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="6.36" length="3.77" shape="-1.60,15.94 -0.43,12.36"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="6.36" length="11.65" shape="-0.43,12.36 -0.33,12.06 2.70,10.07 6.32,10.28 9.36,13.01"/>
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
        <lane id="A1B1_0" index="0" speed="16.67" length="182.50" shape="105.46,173.86 287.96,173.86"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="16.67" length="182.49" shape="100.61,179.86 9.36,337.90"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="16.67" length="182.50" shape="97.84,172.66 6.59,14.61"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="16.67" length="182.50" shape="287.96,177.06 105.46,177.06"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="16.67" length="319.02" shape="290.89,184.82 14.61,344.32"/>
    </edge>
    <edge id="B1B3" from="B1" to="B3" priority="-1">
        <lane id="B1B3_0" index="0" speed="16.67" length="319.03" shape="289.29,168.87 13.01,9.36"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="16.67" length="182.49" shape="6.59,336.30 97.84,178.26"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="16.67" length="319.02" shape="13.01,341.55 289.29,182.05"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="16.67" length="319.03" shape="-1.60,334.97 -1.60,15.94"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="16.67" length="182.50" shape="9.36,13.01 100.61,171.06"/>
    </edge>
    <edge id="B3B1" from="B3" to="B1" priority="-1">
        <lane id="B3B1_0" index="0" speed="16.67" length="319.03" shape="14.61,6.59 290.89,166.10"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="16.67" length="319.03" shape="1.60,15.94 1.60,334.97"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="27" state="GGrrrr"/>
        <phase duration="3"  state="yyrrrr"/>
        <phase duration="27" state="rrGGrr"/>
        <phase duration="3"  state="rryyrr"/>
        <phase duration="27" state="rrrrGG"/>
        <phase duration="3"  state="rrrryy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="101.30" y="175.46" incLanes="B1A1_0 B3A1_0 B2A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0" shape="105.46,178.66 105.46,172.26 104.05,172.04 103.44,171.76 102.89,171.37 102.41,170.87 101.99,170.26 96.45,173.46 96.96,174.79 97.03,175.46 96.96,176.13 96.77,176.79 96.45,177.46 101.99,180.66 102.89,179.55 103.44,179.16 104.05,178.88 104.72,178.72">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="303.90" y="175.46" incLanes="B3B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_6_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0" shape="291.69,164.72 288.49,170.26 287.96,172.26 287.96,178.66 288.49,180.66 291.69,186.20 296.86,182.62 299.96,179.04 301.00,175.46 299.96,171.88 296.86,168.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="0.00" y="350.91" incLanes="B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_6_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0" shape="15.41,345.71 12.21,340.17 10.74,338.70 5.20,335.50 3.20,334.97 -3.20,334.97 -2.68,341.23 -1.13,345.71 1.45,348.40 5.07,349.29 9.72,348.40">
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

    <junction id=":B1_6_0" type="internal" x="293.41" y="168.91" incLanes=":B1_1_0 B2B1_0" intLanes=":B1_3_0 :B1_4_0 :B1_5_0"/>
    <junction id=":B2_6_0" type="internal" x="10.92" y="345.10" incLanes=":B2_1_0 B3B2_0" intLanes=":B2_3_0 :B2_4_0 :B2_5_0"/>
    <junction id=":B3_6_0" type="internal" x="-0.43" y="12.36" incLanes=":B3_1_0 B1B3_0" intLanes=":B3_3_0 :B3_4_0 :B3_5_0"/>

    <connection from="A1B1" to="B1B3" fromLane="0" toLane="0" via=":B1_2_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_2_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_2_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3B1" fromLane="0" toLane="0" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="l" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="l" state="M"/>
    <connection from="B1B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" dir="l" state="m"/>
    <connection from="B1B3" to="B3A1" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="M"/>
    <connection from="B1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_5_0" dir="r" state="M"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="O"/>
    <connection from="B2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="O"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B3" fromLane="0" toLane="0" via=":B1_5_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3B1" fromLane="0" toLane="0" via=":B3_0_0" dir="l" state="M"/>
    <connection from="B2B3" to="B3A1" fromLane="0" toLane="0" via=":B3_1_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="r" state="o"/>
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
