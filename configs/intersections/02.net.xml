<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:18.828429+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="4"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="221.8"/>
    </spider_network>

    <output>
        <output-file value="02.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="16.67"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="27"/>
        <tls.yellow.time value="3"/>
        <tls.default-type value="actuated"/>
        <tls.layout value="incoming"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="221.80,221.80" convBoundary="0.00,0.00,443.60,443.60" origBoundary="-221.80,-221.80,221.80,221.80" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="217.00,232.20 216.65,229.75 215.60,228.00 213.85,226.95 211.40,226.60"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="16.67" length="20.80" shape="217.00,232.20 217.00,211.40"/>
        <lane id=":A1_1_1" index="1" speed="16.67" length="20.80" shape="220.20,232.20 220.20,211.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.26" length="19.35" shape="220.20,232.20 220.95,226.95 223.20,223.20 226.95,220.95 232.20,220.20"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="232.20,226.60 229.75,226.95 228.00,228.00 226.95,229.75 226.60,232.20"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="16.67" length="20.80" shape="232.20,226.60 211.40,226.60"/>
        <lane id=":A1_5_1" index="1" speed="16.67" length="20.80" shape="232.20,223.40 211.40,223.40"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="9.26" length="19.35" shape="232.20,223.40 226.95,222.65 223.20,220.40 220.95,216.65 220.20,211.40"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="226.60,211.40 226.95,213.85 228.00,215.60 229.75,216.65 232.20,217.00"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="16.67" length="20.80" shape="226.60,211.40 226.60,232.20"/>
        <lane id=":A1_9_1" index="1" speed="16.67" length="20.80" shape="223.40,211.40 223.40,232.20"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.26" length="19.35" shape="223.40,211.40 222.65,216.65 220.40,220.40 216.65,222.65 211.40,223.40"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="211.40,217.00 213.85,216.65 215.60,215.60 216.65,213.85 217.00,211.40"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="16.67" length="20.80" shape="211.40,217.00 232.20,217.00"/>
        <lane id=":A1_13_1" index="1" speed="16.67" length="20.80" shape="211.40,220.20 232.20,220.20"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="9.26" length="19.35" shape="211.40,220.20 216.65,220.95 220.40,223.20 222.65,226.95 223.40,232.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="12.99" length="39.11" shape="433.24,204.65 439.67,213.23 441.81,221.80 439.67,230.37 433.24,238.95"/>
        <lane id=":B1_0_1" index="1" speed="12.13" length="33.95" shape="430.98,206.91 436.56,214.36 438.42,221.80 436.56,229.24 430.98,236.69"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.14" length="6.17" shape="430.98,206.91 434.13,212.22"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.14" length="17.40" shape="434.13,212.22 434.26,212.45 433.91,217.79 430.38,221.81 424.15,223.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="5.47" length="9.74" shape="424.15,217.00 427.24,216.65 428.66,215.61 428.39,213.87 426.45,211.44"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="8.14" length="23.57" shape="424.15,220.20 430.38,221.79 433.91,225.81 434.26,231.15 430.98,236.69"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="5.47" length="9.74" shape="426.45,232.16 428.39,229.73 428.66,227.99 427.24,226.95 424.15,226.60"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="10.18" length="23.63" shape="426.45,232.16 430.34,226.98 431.63,221.80 430.34,216.62 426.45,211.44"/>
        <lane id=":B1_6_1" index="1" speed="11.20" length="28.79" shape="428.71,234.42 433.45,228.11 435.03,221.80 433.45,215.49 428.71,209.18"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="12.99" length="39.11" shape="238.95,433.24 230.37,439.67 221.80,441.81 213.23,439.67 204.65,433.24"/>
        <lane id=":B2_0_1" index="1" speed="12.13" length="33.95" shape="236.69,430.98 229.24,436.56 221.80,438.42 214.36,436.56 206.91,430.98"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.14" length="6.17" shape="236.69,430.98 231.38,434.13"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.14" length="17.40" shape="231.38,434.13 231.15,434.26 225.81,433.91 221.79,430.38 220.20,424.15"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="5.47" length="9.74" shape="226.60,424.15 226.95,427.24 227.99,428.66 229.73,428.39 232.16,426.45"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="8.14" length="23.57" shape="223.40,424.15 221.81,430.38 217.79,433.91 212.45,434.26 206.91,430.98"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="5.47" length="9.74" shape="211.44,426.45 213.87,428.39 215.61,428.66 216.65,427.24 217.00,424.15"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="10.18" length="23.63" shape="211.44,426.45 216.62,430.34 221.80,431.63 226.98,430.34 232.16,426.45"/>
        <lane id=":B2_6_1" index="1" speed="11.20" length="28.79" shape="209.18,428.71 215.49,433.45 221.80,435.03 228.11,433.45 234.42,428.71"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="12.99" length="39.11" shape="10.36,238.95 3.93,230.37 1.79,221.80 3.93,213.23 10.36,204.65"/>
        <lane id=":B3_0_1" index="1" speed="12.13" length="33.95" shape="12.62,236.69 7.04,229.24 5.18,221.80 7.04,214.36 12.62,206.91"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.14" length="6.17" shape="12.62,236.69 9.47,231.38"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.14" length="17.40" shape="9.47,231.38 9.34,231.15 9.69,225.81 13.22,221.79 19.45,220.20"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.47" length="9.74" shape="19.45,226.60 16.36,226.95 14.94,227.99 15.21,229.73 17.15,232.16"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="8.14" length="23.57" shape="19.45,223.40 13.22,221.81 9.69,217.79 9.34,212.45 12.62,206.91"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="5.47" length="9.74" shape="17.15,211.44 15.21,213.87 14.94,215.61 16.36,216.65 19.45,217.00"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="10.18" length="23.63" shape="17.15,211.44 13.26,216.62 11.97,221.80 13.26,226.98 17.15,232.16"/>
        <lane id=":B3_6_1" index="1" speed="11.20" length="28.79" shape="14.89,209.18 10.15,215.49 8.57,221.80 10.15,228.11 14.89,234.42"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="5.47" length="9.74" shape="217.00,19.45 216.65,16.36 215.61,14.94 213.87,15.21 211.44,17.15"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="8.14" length="23.57" shape="220.20,19.45 221.79,13.22 225.81,9.69 231.15,9.34 236.69,12.62"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="5.47" length="9.74" shape="232.16,17.15 229.73,15.21 227.99,14.94 226.95,16.36 226.60,19.45"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="10.18" length="23.63" shape="232.16,17.15 226.98,13.26 221.80,11.97 216.62,13.26 211.44,17.15"/>
        <lane id=":B4_3_1" index="1" speed="11.20" length="28.79" shape="234.42,14.89 228.11,10.15 221.80,8.57 215.49,10.15 209.18,14.89"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="12.99" length="39.11" shape="204.65,10.36 213.23,3.93 221.80,1.79 230.37,3.93 238.95,10.36"/>
        <lane id=":B4_5_1" index="1" speed="12.13" length="33.95" shape="206.91,12.62 214.36,7.04 221.80,5.18 229.24,7.04 236.69,12.62"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="8.14" length="6.17" shape="206.91,12.62 212.22,9.47"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.14" length="17.40" shape="212.22,9.47 212.45,9.34 217.79,9.69 221.81,13.22 223.40,19.45"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="16.67" length="191.95" shape="232.20,217.00 424.15,217.00"/>
        <lane id="A1B1_1" index="1" speed="16.67" length="191.95" shape="232.20,220.20 424.15,220.20"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="16.67" length="191.95" shape="226.60,232.20 226.60,424.15"/>
        <lane id="A1B2_1" index="1" speed="16.67" length="191.95" shape="223.40,232.20 223.40,424.15"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="16.67" length="191.95" shape="211.40,226.60 19.45,226.60"/>
        <lane id="A1B3_1" index="1" speed="16.67" length="191.95" shape="211.40,223.40 19.45,223.40"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="16.67" length="191.95" shape="217.00,211.40 217.00,19.45"/>
        <lane id="A1B4_1" index="1" speed="16.67" length="191.95" shape="220.20,211.40 220.20,19.45"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="16.67" length="191.95" shape="424.15,226.60 232.20,226.60"/>
        <lane id="B1A1_1" index="1" speed="16.67" length="191.95" shape="424.15,223.40 232.20,223.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="16.67" length="274.77" shape="433.24,238.95 238.95,433.24"/>
        <lane id="B1B2_1" index="1" speed="16.67" length="274.77" shape="430.98,236.69 236.69,430.98"/>
    </edge>
    <edge id="B1B4" from="B1" to="B4" priority="-1">
        <lane id="B1B4_0" index="0" speed="16.67" length="274.77" shape="426.45,211.44 232.16,17.15"/>
        <lane id="B1B4_1" index="1" speed="16.67" length="274.77" shape="428.71,209.18 234.42,14.89"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="16.67" length="191.95" shape="217.00,424.15 217.00,232.20"/>
        <lane id="B2A1_1" index="1" speed="16.67" length="191.95" shape="220.20,424.15 220.20,232.20"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="16.67" length="274.77" shape="232.16,426.45 426.45,232.16"/>
        <lane id="B2B1_1" index="1" speed="16.67" length="274.77" shape="234.42,428.71 428.71,234.42"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="16.67" length="274.77" shape="204.65,433.24 10.36,238.95"/>
        <lane id="B2B3_1" index="1" speed="16.67" length="274.77" shape="206.91,430.98 12.62,236.69"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="16.67" length="191.95" shape="19.45,217.00 211.40,217.00"/>
        <lane id="B3A1_1" index="1" speed="16.67" length="191.95" shape="19.45,220.20 211.40,220.20"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="16.67" length="274.77" shape="17.15,232.16 211.44,426.45"/>
        <lane id="B3B2_1" index="1" speed="16.67" length="274.77" shape="14.89,234.42 209.18,428.71"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="16.67" length="274.77" shape="10.36,204.65 204.65,10.36"/>
        <lane id="B3B4_1" index="1" speed="16.67" length="274.77" shape="12.62,206.91 206.91,12.62"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="16.67" length="191.95" shape="226.60,19.45 226.60,211.40"/>
        <lane id="B4A1_1" index="1" speed="16.67" length="191.95" shape="223.40,19.45 223.40,211.40"/>
    </edge>
    <edge id="B4B1" from="B4" to="B1" priority="-1">
        <lane id="B4B1_0" index="0" speed="16.67" length="274.77" shape="238.95,10.36 433.24,204.65"/>
        <lane id="B4B1_1" index="1" speed="16.67" length="274.77" shape="236.69,12.62 430.98,206.91"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="16.67" length="274.77" shape="211.44,17.15 17.15,211.44"/>
        <lane id="B4B3_1" index="1" speed="16.67" length="274.77" shape="209.18,14.89 14.89,209.18"/>
    </edge>

    <tlLogic id="A1" type="actuated" programID="0" offset="0">
        <phase duration="27" state="GGGGrrrrrrrrrrrr" minDur="7" maxDur="50"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrr"/>
        <phase duration="27" state="rrrrGGGGrrrrrrrr" minDur="7" maxDur="50"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrr"/>
        <phase duration="27" state="rrrrrrrrGGGGrrrr" minDur="7" maxDur="50"/>
        <phase duration="3"  state="rrrrrrrryyyyrrrr"/>
        <phase duration="27" state="rrrrrrrrrrrrGGGG" minDur="7" maxDur="50"/>
        <phase duration="3"  state="rrrrrrrrrrrryyyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="221.80" y="221.80" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_15_0" shape="215.40,232.20 228.20,232.20 228.64,229.98 229.20,229.20 229.98,228.64 230.98,228.31 232.20,228.20 232.20,215.40 229.98,214.96 229.20,214.40 228.64,213.62 228.31,212.62 228.20,211.40 215.40,211.40 214.96,213.62 214.40,214.40 213.62,214.96 212.62,215.29 211.40,215.40 211.40,228.20 213.62,228.64 214.40,229.20 214.96,229.98 215.29,230.98">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="443.60" y="221.80" incLanes="B4B1_0 B4B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_8_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1" shape="434.37,203.52 425.32,212.57 426.45,214.14 426.44,214.69 426.06,215.09 425.29,215.32 424.15,215.40 424.15,228.20 426.06,228.51 426.44,228.91 426.45,229.46 426.07,230.16 425.32,231.03 434.37,240.08 439.45,233.99 442.50,227.89 443.51,221.80 442.50,215.71 439.45,209.61">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="221.80" y="443.60" incLanes="B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="240.08,434.37 231.03,425.32 229.46,426.45 228.91,426.44 228.51,426.06 228.28,425.29 228.20,424.15 215.40,424.15 215.09,426.06 214.69,426.44 214.14,426.45 213.44,426.07 212.57,425.32 203.52,434.37 209.61,439.45 215.71,442.50 221.80,443.51 227.89,442.50 233.99,439.45">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="221.80" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_8_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1" shape="9.23,240.08 18.28,231.03 17.15,229.46 17.16,228.91 17.54,228.51 18.31,228.28 19.45,228.20 19.45,215.40 17.54,215.09 17.16,214.69 17.15,214.14 17.53,213.44 18.28,212.57 9.23,203.52 4.15,209.61 1.10,215.71 0.09,221.80 1.10,227.89 4.15,233.99">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="221.80" y="0.00" incLanes="A1B4_0 A1B4_1 B1B4_0 B1B4_1 B3B4_0 B3B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_3_0 :B4_3_1 :B4_5_0 :B4_5_1 :B4_8_0" shape="215.40,19.45 228.20,19.45 228.51,17.54 228.91,17.16 229.46,17.15 230.16,17.53 231.03,18.28 240.08,9.23 233.99,4.15 227.89,1.10 221.80,0.09 215.71,1.10 209.61,4.15 203.52,9.23 212.57,18.28 214.14,17.15 214.69,17.16 215.09,17.54 215.32,18.31">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>

    <junction id=":B1_8_0" type="internal" x="434.13" y="212.22" incLanes=":B1_2_0 B2B1_0 B2B1_1" intLanes=":B1_4_0 :B1_6_0 :B1_6_1"/>
    <junction id=":B2_8_0" type="internal" x="231.38" y="434.13" incLanes=":B2_2_0 B3B2_0 B3B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":B3_8_0" type="internal" x="9.47" y="231.38" incLanes=":B3_2_0 B4B3_0 B4B3_1" intLanes=":B3_4_0 :B3_6_0 :B3_6_1"/>
    <junction id=":B4_8_0" type="internal" x="212.22" y="9.47" incLanes=":B4_7_0 B1B4_0 B1B4_1" intLanes=":B4_1_0 :B4_3_0 :B4_3_1"/>

    <connection from="A1B1" to="B1B4" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3B4" fromLane="1" toLane="1" via=":B3_4_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="m"/>
    <connection from="A1B4" to="B4B1" fromLane="1" toLane="1" via=":B4_1_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="1" toLane="1" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="L" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_0_1" dir="L" state="M"/>
    <connection from="B1B2" to="B2A1" fromLane="1" toLane="1" via=":B2_2_0" dir="l" state="m"/>
    <connection from="B1B4" to="B4A1" fromLane="0" toLane="0" via=":B4_2_0" dir="r" state="M"/>
    <connection from="B1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" dir="R" state="M"/>
    <connection from="B1B4" to="B4B3" fromLane="1" toLane="1" via=":B4_3_1" dir="R" state="M"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2A1" to="A1B4" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B4" fromLane="0" toLane="0" via=":B1_6_0" dir="R" state="M"/>
    <connection from="B2B1" to="B1B4" fromLane="1" toLane="1" via=":B1_6_1" dir="R" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_0_0" dir="L" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_0_1" dir="L" state="M"/>
    <connection from="B2B3" to="B3A1" fromLane="1" toLane="1" via=":B3_2_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="1" toLane="1" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" dir="R" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_6_1" dir="R" state="M"/>
    <connection from="B3B4" to="B4B1" fromLane="0" toLane="0" via=":B4_5_0" dir="L" state="M"/>
    <connection from="B3B4" to="B4B1" fromLane="1" toLane="1" via=":B4_5_1" dir="L" state="M"/>
    <connection from="B3B4" to="B4A1" fromLane="1" toLane="1" via=":B4_7_0" dir="l" state="m"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="O"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="B4A1" to="A1B3" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="B4B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="L" state="M"/>
    <connection from="B4B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_1" dir="L" state="M"/>
    <connection from="B4B1" to="B1A1" fromLane="1" toLane="1" via=":B1_2_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_5_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_6_0" dir="R" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_6_1" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B1_2" to="B1A1" fromLane="0" toLane="1" via=":B1_8_0" dir="l" state="m"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B1_6" to="B1B4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B2_2" to="B2A1" fromLane="0" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from=":B2_8" to="B2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_5" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="1" via=":B3_8_0" dir="l" state="m"/>
    <connection from=":B3_8" to="B3A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_5" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B4_0" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B4_5" to="B4B1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B4_5" to="B4B1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B4_7" to="B4A1" fromLane="0" toLane="1" via=":B4_8_0" dir="l" state="m"/>
    <connection from=":B4_8" to="B4A1" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
