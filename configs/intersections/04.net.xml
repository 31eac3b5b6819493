<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:19.181614+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="3"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="219.7"/>
    </spider_network>

    <output>
        <output-file value="04.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="16.67"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="25"/>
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

    <location netOffset="109.85,190.27" convBoundary="0.00,0.00,329.55,380.53" origBoundary="-109.85,-190.27,219.70,190.27" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.75" length="5.88" shape="114.01,191.87 112.49,192.05 111.18,192.57 110.07,193.45 109.16,194.67"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.31" length="9.24" shape="114.01,191.87 111.63,191.59 109.56,190.77 107.81,189.39 106.39,187.47"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="6.75" length="5.88" shape="109.16,185.87 110.07,187.09 111.18,187.97 112.49,188.49 114.01,188.67"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="8.31" length="9.24" shape="109.16,185.87 110.11,188.07 110.43,190.27 110.11,192.47 109.16,194.67"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.75" length="5.88" shape="106.39,193.07 106.99,191.67 107.19,190.27 106.99,188.87 106.39,187.47"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.31" length="9.24" shape="106.39,193.07 107.81,191.14 109.56,189.77 111.63,188.94 114.01,188.67"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="9.00" length="25.54" shape="316.54,180.91 322.62,185.59 324.65,190.27 322.62,194.95 316.54,199.63"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="6.36" length="3.77" shape="316.54,180.91 319.06,183.72"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.36" length="11.65" shape="319.06,183.72 319.27,183.95 319.49,187.57 317.49,190.60 313.61,191.87"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="5.53" length="11.20" shape="313.61,188.67 317.43,188.36 318.93,187.42 318.10,185.87 314.94,183.68"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.36" length="15.42" shape="313.61,188.67 317.49,189.94 319.48,192.97 319.27,196.59 316.54,199.63"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="5.53" length="11.20" shape="314.94,196.86 318.10,194.67 318.93,193.12 317.43,192.18 313.61,191.87"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="7.64" length="17.97" shape="314.94,196.86 319.22,193.56 320.65,190.27 319.22,186.98 314.94,183.68"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="9.00" length="25.54" shape="14.61,373.94 7.52,376.87 2.45,376.28 -0.59,372.19 -1.60,364.59"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="6.36" length="3.77" shape="14.61,373.94 10.92,374.72"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.36" length="11.65" shape="10.92,374.72 10.61,374.79 7.37,373.16 5.74,369.92 6.59,365.92"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="5.53" length="11.20" shape="9.36,367.52 7.72,370.99 7.78,372.75 9.54,372.81 13.01,371.17"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.36" length="15.42" shape="9.36,367.52 6.32,370.25 2.70,370.47 -0.33,368.47 -1.60,364.59"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="5.53" length="11.20" shape="1.60,364.59 1.91,368.41 2.85,369.91 4.40,369.08 6.59,365.92"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="7.64" length="17.97" shape="1.60,364.59 2.31,369.94 4.45,372.82 8.02,373.23 13.01,371.17"/>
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
        <lane id="A1B1_0" index="0" speed="16.67" length="199.60" shape="114.01,188.67 313.61,188.67"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="16.67" length="199.60" shape="109.16,194.67 9.36,367.52"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="16.67" length="199.60" shape="106.39,187.47 6.59,14.61"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="16.67" length="199.60" shape="313.61,191.87 114.01,191.87"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="16.67" length="348.64" shape="316.54,199.63 14.61,373.94"/>
    </edge>
    <edge id="B1B3" from="B1" to="B3" priority="-1">
        <lane id="B1B3_0" index="0" speed="16.67" length="348.65" shape="314.94,183.68 13.01,9.36"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="16.67" length="199.60" shape="6.59,365.92 106.39,193.07"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="16.67" length="348.64" shape="13.01,371.17 314.94,196.86"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="16.67" length="348.64" shape="-1.60,364.59 -1.60,15.94"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="16.67" length="199.60" shape="9.36,13.01 109.16,185.87"/>
    </edge>
    <edge id="B3B1" from="B3" to="B1" priority="-1">
        <lane id="B3B1_0" index="0" speed="16.67" length="348.65" shape="14.61,6.59 316.54,180.91"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="16.67" length="348.64" shape="1.60,15.94 1.60,364.59"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="25" state="GGrrrr"/>
        <phase duration="3"  state="yyrrrr"/>
        <phase duration="25" state="rrGGrr"/>
        <phase duration="3"  state="rryyrr"/>
        <phase duration="25" state="rrrrGG"/>
        <phase duration="3"  state="rrrryy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="109.85" y="190.27" incLanes="B1A1_0 B3A1_0 B2A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0" shape="114.01,193.47 114.01,187.07 112.60,186.85 111.99,186.57 111.44,186.18 110.96,185.68 110.54,185.07 105.00,188.27 105.51,189.60 105.58,190.27 105.51,190.94 105.32,191.60 105.00,192.27 110.54,195.47 111.44,194.36 111.99,193.97 112.60,193.69 113.27,193.53">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="329.55" y="190.27" incLanes="B3B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_6_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0" shape="317.34,179.53 314.14,185.07 313.61,187.07 313.61,193.47 314.14,195.47 317.34,201.01 322.51,197.43 325.61,193.85 326.65,190.27 325.61,186.69 322.51,183.11">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="0.00" y="380.53" incLanes="B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_6_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0" shape="15.41,375.33 12.21,369.79 10.74,368.32 5.20,365.12 3.20,364.59 -3.20,364.59 -2.68,370.85 -1.13,375.33 1.45,378.02 5.07,378.91 9.72,378.02">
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

    <junction id=":B1_6_0" type="internal" x="319.06" y="183.72" incLanes=":B1_1_0 B2B1_0" intLanes=":B1_3_0 :B1_4_0 :B1_5_0"/>
    <junction id=":B2_6_0" type="internal" x="10.92" y="374.72" incLanes=":B2_1_0 B3B2_0" intLanes=":B2_3_0 :B2_4_0 :B2_5_0"/>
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
