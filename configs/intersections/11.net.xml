<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:20.978694+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="3"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="403.1"/>
    </spider_network>

    <output>
        <output-file value="11.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="8.33"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="39"/>
        <tls.yellow.time value="3"/>
        <tls.default-type value="static"/>
        <tls.layout value="opposites"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="201.55,349.09" convBoundary="0.00,0.00,604.65,698.19" origBoundary="-201.55,-349.09,403.10,349.09" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.75" length="5.88" shape="207.55,353.89 206.04,354.07 204.73,354.59 203.61,355.47 202.70,356.69"/>
        <lane id=":A1_0_1" index="1" speed="8.31" length="9.24" shape="207.55,350.69 205.17,350.97 203.11,351.79 201.36,353.17 199.93,355.09"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="8.33" length="12.60" shape="207.55,350.69 204.31,350.32 201.49,349.19 199.11,347.32 197.16,344.69"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.75" length="5.88" shape="202.70,341.49 203.61,342.71 204.73,343.59 206.04,344.11 207.55,344.29"/>
        <lane id=":A1_3_1" index="1" speed="8.31" length="9.24" shape="199.93,343.09 201.36,345.01 203.11,346.39 205.17,347.21 207.55,347.49"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.33" length="3.02" shape="199.93,343.09 201.13,345.86"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="8.33" length="9.58" shape="201.13,345.86 201.23,346.09 201.67,349.09 201.23,352.09 199.93,355.09"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.75" length="5.88" shape="194.39,351.89 195.00,350.49 195.20,349.09 195.00,347.69 194.39,346.29"/>
        <lane id=":A1_6_1" index="1" speed="8.31" length="9.24" shape="197.16,353.49 198.11,351.29 198.43,349.09 198.11,346.89 197.16,344.69"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="8.33" length="12.60" shape="197.16,353.49 199.11,350.87 201.49,348.99 204.31,347.87 207.55,347.49"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="8.33" length="46.23" shape="582.90,330.99 592.70,339.47 595.96,349.09 592.70,358.71 582.90,367.19"/>
        <lane id=":B1_0_1" index="1" speed="8.33" length="39.15" shape="581.30,333.76 589.60,340.95 592.36,349.09 589.60,357.23 581.30,364.42"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="7.75" length="3.77" shape="581.30,333.76 583.82,336.57"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="7.75" length="20.06" shape="583.82,336.57 585.52,338.46 585.85,344.05 582.77,348.73 576.76,350.69"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="5.53" length="11.20" shape="576.76,344.29 580.59,343.98 582.08,343.04 581.26,341.49 578.10,339.30"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="7.75" length="23.83" shape="576.76,347.49 582.77,349.45 585.85,354.13 585.52,359.72 581.30,364.42"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="5.53" length="11.20" shape="578.10,358.88 581.26,356.69 582.08,355.14 580.59,354.20 576.76,353.89"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="8.33" length="26.71" shape="578.10,358.88 584.46,353.98 586.58,349.09 584.46,344.20 578.10,339.30"/>
        <lane id=":B1_6_1" index="1" speed="8.33" length="34.27" shape="579.70,361.65 587.86,355.37 590.58,349.09 587.86,342.81 579.70,336.53"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="8.33" length="46.23" shape="26.55,688.40 14.30,692.65 4.34,690.67 -2.35,683.03 -4.80,670.30"/>
        <lane id=":B2_0_1" index="1" speed="8.33" length="39.15" shape="24.95,685.63 14.58,689.23 6.14,687.55 0.47,681.08 -1.60,670.30"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="7.75" length="3.77" shape="24.95,685.63 21.26,686.41"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="7.75" length="20.06" shape="21.26,686.41 18.77,686.94 13.77,684.42 11.25,679.42 12.56,673.24"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="5.53" length="11.20" shape="18.10,676.44 16.46,679.91 16.52,681.67 18.28,681.73 21.75,680.09"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="7.75" length="23.83" shape="15.33,674.84 10.63,679.06 5.04,679.39 0.36,676.31 -1.60,670.30"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="5.53" length="11.20" shape="4.80,670.30 5.11,674.13 6.05,675.62 7.60,674.80 9.79,671.64"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="8.33" length="26.71" shape="4.80,670.30 5.86,678.26 9.04,682.54 14.33,683.15 21.75,680.09"/>
        <lane id=":B2_6_1" index="1" speed="8.33" length="34.27" shape="1.60,670.30 2.96,680.51 7.04,686.00 13.83,686.79 23.35,682.86"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="8.33" length="46.23" shape="-4.80,27.88 -2.35,15.16 4.34,7.52 14.30,5.54 26.55,9.79"/>
        <lane id=":B3_0_1" index="1" speed="8.33" length="39.15" shape="-1.60,27.88 0.47,17.11 6.14,10.64 14.58,8.96 24.95,12.56"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="7.75" length="3.77" shape="-1.60,27.88 -0.43,24.30"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="7.75" length="20.06" shape="-0.43,24.30 0.36,21.88 5.04,18.80 10.63,19.13 15.33,23.35"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.53" length="11.20" shape="9.79,26.55 7.60,23.39 6.05,22.57 5.11,24.06 4.80,27.88"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="7.75" length="23.83" shape="12.56,24.95 11.25,18.77 13.77,13.77 18.77,11.25 24.95,12.56"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="5.53" length="11.20" shape="21.75,18.10 18.28,16.46 16.52,16.52 16.46,18.28 18.10,21.75"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="8.33" length="26.71" shape="21.75,18.10 14.33,15.04 9.04,15.65 5.86,19.93 4.80,27.88"/>
        <lane id=":B3_6_1" index="1" speed="8.33" length="34.27" shape="23.35,15.33 13.83,11.40 7.04,12.19 2.96,17.68 1.60,27.88"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="8.33" length="369.21" shape="207.55,344.29 576.76,344.29"/>
        <lane id="A1B1_1" index="1" speed="8.33" length="369.21" shape="207.55,347.49 576.76,347.49"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="8.33" length="369.21" shape="202.70,356.69 18.10,676.44"/>
        <lane id="A1B2_1" index="1" speed="8.33" length="369.21" shape="199.93,355.09 15.33,674.84"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="8.33" length="369.21" shape="194.39,346.29 9.79,26.55"/>
        <lane id="A1B3_1" index="1" speed="8.33" length="369.21" shape="197.16,344.69 12.56,24.95"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="8.33" length="369.21" shape="576.76,353.89 207.55,353.89"/>
        <lane id="B1A1_1" index="1" speed="8.33" length="369.21" shape="576.76,350.69 207.55,350.69"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="8.33" length="642.42" shape="582.90,367.19 26.55,688.40"/>
        <lane id="B1B2_1" index="1" speed="8.33" length="642.42" shape="581.30,364.42 24.95,685.63"/>
    </edge>
    <edge id="B1B3" from="B1" to="B3" priority="-1">
        <lane id="B1B3_0" index="0" speed="8.33" length="642.42" shape="578.10,339.30 21.75,18.10"/>
        <lane id="B1B3_1" index="1" speed="8.33" length="642.42" shape="579.70,336.53 23.35,15.33"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="8.33" length="369.21" shape="9.79,671.64 194.39,351.89"/>
        <lane id="B2A1_1" index="1" speed="8.33" length="369.21" shape="12.56,673.24 197.16,353.49"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="8.33" length="642.42" shape="21.75,680.09 578.10,358.88"/>
        <lane id="B2B1_1" index="1" speed="8.33" length="642.42" shape="23.35,682.86 579.70,361.65"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="8.33" length="642.42" shape="-4.80,670.30 -4.80,27.88"/>
        <lane id="B2B3_1" index="1" speed="8.33" length="642.42" shape="-1.60,670.30 -1.60,27.88"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="8.33" length="369.21" shape="18.10,21.75 202.70,341.49"/>
        <lane id="B3A1_1" index="1" speed="8.33" length="369.21" shape="15.33,23.35 199.93,343.09"/>
    </edge>
    <edge id="B3B1" from="B3" to="B1" priority="-1">
        <lane id="B3B1_0" index="0" speed="8.33" length="642.42" shape="26.55,9.79 582.90,330.99"/>
        <lane id="B3B1_1" index="1" speed="8.33" length="642.42" shape="24.95,12.56 581.30,333.76"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="8.33" length="642.42" shape="4.80,27.88 4.80,670.30"/>
        <lane id="B3B2_1" index="1" speed="8.33" length="642.42" shape="1.60,27.88 1.60,670.30"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="39" state="GGGGGgrrr"/>
        <phase duration="3"  state="GGyyyyrrr"/>
        <phase duration="39" state="GGrrrrGGG"/>
        <phase duration="3"  state="GGrrrryyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="201.55" y="349.09" incLanes="B1A1_0 B1A1_1 B3A1_0 B3A1_1 B2A1_0 B2A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_2_0 :A1_3_0 :A1_3_1 :A1_9_0 :A1_6_0 :A1_6_1 :A1_8_0" shape="207.55,355.49 207.55,342.69 206.14,342.47 205.53,342.19 204.99,341.80 204.51,341.30 204.09,340.69 193.01,347.09 193.52,348.42 193.58,349.09 193.52,349.76 193.33,350.42 193.01,351.09 204.09,357.49 204.99,356.38 205.53,355.99 206.14,355.71 206.82,355.55">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000111" foes="100000111" cont="1"/>
        <request index="6" response="000000100" foes="000000100" cont="0"/>
        <request index="7" response="000000100" foes="000000100" cont="0"/>
        <request index="8" response="000111100" foes="000111100" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="604.65" y="349.09" incLanes="B3B1_0 B3B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_8_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1" shape="583.70,329.60 577.30,340.69 576.76,342.69 576.76,355.49 577.30,357.49 583.70,368.58 593.08,362.08 598.70,355.58 600.58,349.09 598.70,342.59 593.08,336.10">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="0.00" y="698.19" incLanes="B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="27.35,689.79 20.95,678.70 19.49,677.24 8.40,670.84 6.40,670.30 -6.40,670.30 -5.46,681.67 -2.65,689.79 2.04,694.66 8.60,696.28 17.04,694.66">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="0.00" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B1B3_0 B1B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_8_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1" shape="-6.40,27.88 6.40,27.88 8.40,27.35 19.49,20.95 20.95,19.48 27.35,8.40 17.04,3.53 8.60,1.90 2.04,3.53 -2.65,8.40 -5.46,16.52">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>

    <junction id=":A1_9_0" type="internal" x="201.13" y="345.86" incLanes=":A1_5_0 B1A1_0 B1A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_2_0 :A1_8_0"/>
    <junction id=":B1_8_0" type="internal" x="583.82" y="336.57" incLanes=":B1_2_0 B2B1_0 B2B1_1" intLanes=":B1_4_0 :B1_6_0 :B1_6_1"/>
    <junction id=":B2_8_0" type="internal" x="21.26" y="686.41" incLanes=":B2_2_0 B3B2_0 B3B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":B3_8_0" type="internal" x="-0.43" y="24.30" incLanes=":B3_2_0 B1B3_0 B1B3_1" intLanes=":B3_4_0 :B3_6_0 :B3_6_1"/>

    <connection from="A1B1" to="B1B3" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3B1" fromLane="1" toLane="1" via=":B3_4_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="B1A1" to="A1B2" fromLane="1" toLane="1" via=":A1_0_1" tl="A1" linkIndex="1" dir="r" state="O"/>
    <connection from="B1A1" to="A1B3" fromLane="1" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="l" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_0_1" dir="l" state="M"/>
    <connection from="B1B2" to="B2A1" fromLane="1" toLane="1" via=":B2_2_0" dir="l" state="m"/>
    <connection from="B1B3" to="B3A1" fromLane="0" toLane="0" via=":B3_5_0" dir="r" state="M"/>
    <connection from="B1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_6_0" dir="r" state="M"/>
    <connection from="B1B3" to="B3B2" fromLane="1" toLane="1" via=":B3_6_1" dir="r" state="M"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="o"/>
    <connection from="B2A1" to="A1B3" fromLane="1" toLane="1" via=":A1_6_1" tl="A1" linkIndex="7" dir="r" state="o"/>
    <connection from="B2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_8_0" tl="A1" linkIndex="8" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B3" fromLane="0" toLane="0" via=":B1_6_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B3" fromLane="1" toLane="1" via=":B1_6_1" dir="r" state="M"/>
    <connection from="B2B3" to="B3B1" fromLane="0" toLane="0" via=":B3_0_0" dir="l" state="M"/>
    <connection from="B2B3" to="B3B1" fromLane="1" toLane="1" via=":B3_0_1" dir="l" state="M"/>
    <connection from="B2B3" to="B3A1" fromLane="1" toLane="1" via=":B3_2_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="O"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_3_1" tl="A1" linkIndex="4" dir="r" state="O"/>
    <connection from="B3A1" to="A1B2" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B3B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="l" state="M"/>
    <connection from="B3B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_1" dir="l" state="M"/>
    <connection from="B3B1" to="B1A1" fromLane="1" toLane="1" via=":B1_2_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_6_1" dir="r" state="M"/>

    <connection from=":A1_0" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_0" to="A1B2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_2" to="A1B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B2" fromLane="0" toLane="1" via=":A1_9_0" dir="l" state="m"/>
    <connection from=":A1_9" to="A1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1B3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B1_2" to="B1A1" fromLane="0" toLane="1" via=":B1_8_0" dir="l" state="m"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1B3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B2_2" to="B2A1" fromLane="0" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from=":B2_8" to="B2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_5" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_0" to="B3B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_0" to="B3B1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="1" via=":B3_8_0" dir="l" state="m"/>
    <connection from=":B3_8" to="B3A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_5" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
