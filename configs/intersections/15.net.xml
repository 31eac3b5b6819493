<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:22.337539+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="3"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="174.8"/>
    </spider_network>

    <output>
        <output-file value="15.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="11.11"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="29"/>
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

    <location netOffset="87.40,151.38" convBoundary="0.00,0.00,262.20,302.76" origBoundary="-87.40,-151.38,174.80,151.38" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.75" length="5.88" shape="93.40,156.18 91.89,156.36 90.58,156.88 89.46,157.76 88.55,158.98"/>
        <lane id=":A1_0_1" index="1" speed="8.31" length="9.24" shape="93.40,152.98 91.02,153.26 88.96,154.08 87.21,155.46 85.78,157.38"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.62" length="12.60" shape="93.40,152.98 90.16,152.60 87.34,151.48 84.96,149.60 83.01,146.98"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.75" length="5.88" shape="88.55,143.78 89.46,145.00 90.58,145.88 91.89,146.40 93.40,146.58"/>
        <lane id=":A1_3_1" index="1" speed="8.31" length="9.24" shape="85.78,145.38 87.21,147.30 88.96,148.68 91.02,149.50 93.40,149.78"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="9.62" length="3.02" shape="85.78,145.38 86.98,148.15"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="9.62" length="9.58" shape="86.98,148.15 87.08,148.38 87.52,151.38 87.08,154.38 85.78,157.38"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.75" length="5.88" shape="80.24,154.18 80.85,152.78 81.05,151.38 80.85,149.98 80.24,148.58"/>
        <lane id=":A1_6_1" index="1" speed="8.31" length="9.24" shape="83.01,155.78 83.96,153.58 84.28,151.38 83.96,149.18 83.01,146.98"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="9.62" length="12.60" shape="83.01,155.78 84.96,153.16 87.34,151.28 90.16,150.16 93.40,149.78"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="11.11" length="46.23" shape="240.45,133.28 250.25,141.76 253.51,151.38 250.25,161.00 240.45,169.48"/>
        <lane id=":B1_0_1" index="1" speed="11.04" length="39.15" shape="238.85,136.05 247.15,143.24 249.91,151.38 247.15,159.52 238.85,166.71"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="7.75" length="3.77" shape="238.85,136.05 241.37,138.86"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="7.75" length="20.06" shape="241.37,138.86 243.07,140.75 243.40,146.34 240.32,151.02 234.31,152.98"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="5.53" length="11.20" shape="234.31,146.58 238.14,146.27 239.63,145.33 238.81,143.78 235.65,141.59"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="7.75" length="23.83" shape="234.31,149.78 240.32,151.74 243.40,156.42 243.07,162.01 238.85,166.71"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="5.53" length="11.20" shape="235.65,161.17 238.81,158.98 239.63,157.43 238.14,156.49 234.31,156.18"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="9.20" length="26.71" shape="235.65,161.17 242.01,156.27 244.13,151.38 242.01,146.49 235.65,141.59"/>
        <lane id=":B1_6_1" index="1" speed="10.36" length="34.27" shape="237.25,163.94 245.41,157.66 248.13,151.38 245.41,145.10 237.25,138.82"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="11.11" length="46.23" shape="26.55,292.97 14.30,297.22 4.34,295.24 -2.35,287.60 -4.80,274.88"/>
        <lane id=":B2_0_1" index="1" speed="11.04" length="39.15" shape="24.95,290.20 14.58,293.80 6.14,292.12 0.47,285.65 -1.60,274.88"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="7.75" length="3.77" shape="24.95,290.20 21.26,290.98"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="7.75" length="20.06" shape="21.26,290.98 18.77,291.51 13.77,288.99 11.25,283.99 12.56,277.81"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="5.53" length="11.20" shape="18.10,281.01 16.46,284.48 16.52,286.24 18.28,286.30 21.75,284.66"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="7.75" length="23.83" shape="15.33,279.41 10.63,283.63 5.04,283.96 0.36,280.88 -1.60,274.88"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="5.53" length="11.20" shape="4.80,274.88 5.11,278.70 6.05,280.19 7.60,279.37 9.79,276.21"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="9.20" length="26.71" shape="4.80,274.88 5.86,282.83 9.04,287.11 14.33,287.72 21.75,284.66"/>
        <lane id=":B2_6_1" index="1" speed="10.36" length="34.27" shape="1.60,274.88 2.96,285.08 7.04,290.57 13.83,291.36 23.35,287.43"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="11.11" length="46.23" shape="-4.80,27.88 -2.35,15.16 4.34,7.52 14.30,5.54 26.55,9.79"/>
        <lane id=":B3_0_1" index="1" speed="11.04" length="39.15" shape="-1.60,27.88 0.47,17.11 6.14,10.64 14.58,8.96 24.95,12.56"/>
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
        <lane id=":B3_6_0" index="0" speed="9.20" length="26.71" shape="21.75,18.10 14.33,15.04 9.04,15.65 5.86,19.93 4.80,27.88"/>
        <lane id=":B3_6_1" index="1" speed="10.36" length="34.27" shape="23.35,15.33 13.83,11.40 7.04,12.19 2.96,17.68 1.60,27.88"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="11.11" length="140.91" shape="93.40,146.58 234.31,146.58"/>
        <lane id="A1B1_1" index="1" speed="11.11" length="140.91" shape="93.40,149.78 234.31,149.78"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="11.11" length="140.91" shape="88.55,158.98 18.10,281.01"/>
        <lane id="A1B2_1" index="1" speed="11.11" length="140.91" shape="85.78,157.38 15.33,279.41"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="11.11" length="140.91" shape="80.24,148.58 9.79,26.55"/>
        <lane id="A1B3_1" index="1" speed="11.11" length="140.91" shape="83.01,146.98 12.56,24.95"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="11.11" length="140.91" shape="234.31,156.18 93.40,156.18"/>
        <lane id="B1A1_1" index="1" speed="11.11" length="140.91" shape="234.31,152.98 93.40,152.98"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="11.11" length="246.99" shape="240.45,169.48 26.55,292.97"/>
        <lane id="B1B2_1" index="1" speed="11.11" length="246.99" shape="238.85,166.71 24.95,290.20"/>
    </edge>
    <edge id="B1B3" from="B1" to="B3" priority="-1">
        <lane id="B1B3_0" index="0" speed="11.11" length="246.99" shape="235.65,141.59 21.75,18.10"/>
        <lane id="B1B3_1" index="1" speed="11.11" length="246.99" shape="237.25,138.82 23.35,15.33"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="11.11" length="140.91" shape="9.79,276.21 80.24,154.18"/>
        <lane id="B2A1_1" index="1" speed="11.11" length="140.91" shape="12.56,277.81 83.01,155.78"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="11.11" length="246.99" shape="21.75,284.66 235.65,161.17"/>
        <lane id="B2B1_1" index="1" speed="11.11" length="246.99" shape="23.35,287.43 237.25,163.94"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="11.11" length="246.99" shape="-4.80,274.88 -4.80,27.88"/>
        <lane id="B2B3_1" index="1" speed="11.11" length="246.99" shape="-1.60,274.88 -1.60,27.88"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="11.11" length="140.91" shape="18.10,21.75 88.55,143.78"/>
        <lane id="B3A1_1" index="1" speed="11.11" length="140.91" shape="15.33,23.35 85.78,145.38"/>
    </edge>
    <edge id="B3B1" from="B3" to="B1" priority="-1">
        <lane id="B3B1_0" index="0" speed="11.11" length="246.99" shape="26.55,9.79 240.45,133.28"/>
        <lane id="B3B1_1" index="1" speed="11.11" length="246.99" shape="24.95,12.56 238.85,136.05"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="11.11" length="246.99" shape="4.80,27.88 4.80,274.88"/>
        <lane id="B3B2_1" index="1" speed="11.11" length="246.99" shape="1.60,27.88 1.60,274.88"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="29" state="GGGGGgrrr"/>
        <phase duration="3"  state="GGyyyyrrr"/>
        <phase duration="29" state="GGrrrrGGG"/>
        <phase duration="3"  state="GGrrrryyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="87.40" y="151.38" incLanes="B1A1_0 B1A1_1 B3A1_0 B3A1_1 B2A1_0 B2A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_2_0 :A1_3_0 :A1_3_1 :A1_9_0 :A1_6_0 :A1_6_1 :A1_8_0" shape="93.40,157.78 93.40,144.98 91.99,144.76 91.38,144.48 90.84,144.09 90.36,143.59 89.94,142.98 78.86,149.38 79.37,150.71 79.43,151.38 79.37,152.05 79.18,152.71 78.86,153.38 89.94,159.78 90.84,158.67 91.38,158.28 91.99,158.00 92.67,157.84">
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
    <junction id="B1" type="priority" x="262.20" y="151.38" incLanes="B3B1_0 B3B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_8_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1" shape="241.25,131.89 234.85,142.98 234.31,144.98 234.31,157.78 234.85,159.78 241.25,170.87 250.63,164.37 256.25,157.88 258.13,151.38 256.25,144.88 250.63,138.39">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="0.00" y="302.76" incLanes="B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="27.35,294.36 20.95,283.27 19.49,281.81 8.40,275.41 6.40,274.88 -6.40,274.88 -5.46,286.24 -2.65,294.36 2.04,299.23 8.60,300.86 17.04,299.23">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="0.00" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B1B3_0 B1B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_8_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1" shape="-6.40,27.88 6.40,27.88 8.40,27.35 19.49,20.95 20.95,19.49 27.35,8.40 17.04,3.53 8.60,1.90 2.04,3.53 -2.65,8.40 -5.46,16.52">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>

    <junction id=":A1_9_0" type="internal" x="86.98" y="148.15" incLanes=":A1_5_0 B1A1_0 B1A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_2_0 :A1_8_0"/>
    <junction id=":B1_8_0" type="internal" x="241.37" y="138.86" incLanes=":B1_2_0 B2B1_0 B2B1_1" intLanes=":B1_4_0 :B1_6_0 :B1_6_1"/>
    <junction id=":B2_8_0" type="internal" x="21.26" y="290.98" incLanes=":B2_2_0 B3B2_0 B3B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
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
