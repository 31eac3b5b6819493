<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:20.321999+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="4"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="299.0"/>
    </spider_network>

    <output>
        <output-file value="09.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="8.33"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="26"/>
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

    <location netOffset="299.00,299.00" convBoundary="0.00,0.00,598.00,598.00" origBoundary="-299.00,-299.00,299.00,299.00" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="294.20,309.40 293.85,306.95 292.80,305.20 291.05,304.15 288.60,303.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.33" length="20.80" shape="294.20,309.40 294.20,288.60"/>
        <lane id=":A1_1_1" index="1" speed="8.33" length="20.80" shape="297.40,309.40 297.40,288.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="8.33" length="5.01" shape="297.40,309.40 298.11,304.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="8.33" length="14.34" shape="298.11,304.44 298.15,304.15 300.40,300.40 304.15,298.15 309.40,297.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="309.40,303.80 306.95,304.15 305.20,305.20 304.15,306.95 303.80,309.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.33" length="20.80" shape="309.40,303.80 288.60,303.80"/>
        <lane id=":A1_5_1" index="1" speed="8.33" length="20.80" shape="309.40,300.60 288.60,300.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="8.33" length="5.01" shape="309.40,300.60 304.44,299.89"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="8.33" length="14.34" shape="304.44,299.89 304.15,299.85 300.40,297.60 298.15,293.85 297.40,288.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="303.80,288.60 304.15,291.05 305.20,292.80 306.95,293.85 309.40,294.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="8.33" length="20.80" shape="303.80,288.60 303.80,309.40"/>
        <lane id=":A1_9_1" index="1" speed="8.33" length="20.80" shape="300.60,288.60 300.60,309.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="8.33" length="5.01" shape="300.60,288.60 299.89,293.56"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="8.33" length="14.34" shape="299.89,293.56 299.85,293.85 297.60,297.60 293.85,299.85 288.60,300.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="288.60,294.20 291.05,293.85 292.80,292.80 293.85,291.05 294.20,288.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="8.33" length="20.80" shape="288.60,294.20 309.40,294.20"/>
        <lane id=":A1_13_1" index="1" speed="8.33" length="20.80" shape="288.60,297.40 309.40,297.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="8.33" length="5.01" shape="288.60,297.40 293.56,298.11"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="8.33" length="14.34" shape="293.56,298.11 293.85,298.15 297.60,300.40 299.85,304.15 300.60,309.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="8.33" length="39.11" shape="587.64,281.85 594.07,290.43 596.21,299.00 594.07,307.57 587.64,316.15"/>
        <lane id=":B1_0_1" index="1" speed="8.33" length="33.95" shape="585.38,284.11 590.96,291.56 592.82,299.00 590.96,306.44 585.38,313.89"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.14" length="6.17" shape="585.38,284.11 588.53,289.42"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.14" length="17.40" shape="588.53,289.42 588.66,289.65 588.31,294.99 584.78,299.01 578.55,300.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="5.47" length="9.74" shape="578.55,294.20 581.64,293.85 583.06,292.81 582.79,291.07 580.85,288.64"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="8.14" length="23.57" shape="578.55,297.40 584.78,298.99 588.31,303.01 588.66,308.35 585.38,313.89"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="5.47" length="9.74" shape="580.85,309.36 582.79,306.93 583.06,305.19 581.64,304.15 578.55,303.80"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="8.33" length="23.63" shape="580.85,309.36 584.74,304.18 586.03,299.00 584.74,293.82 580.85,288.64"/>
        <lane id=":B1_6_1" index="1" speed="8.33" length="28.79" shape="583.11,311.62 587.85,305.31 589.43,299.00 587.85,292.69 583.11,286.38"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="8.33" length="39.11" shape="316.15,587.64 307.57,594.07 299.00,596.21 290.43,594.07 281.85,587.64"/>
        <lane id=":B2_0_1" index="1" speed="8.33" length="33.95" shape="313.89,585.38 306.44,590.96 299.00,592.82 291.56,590.96 284.11,585.38"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.14" length="6.17" shape="313.89,585.38 308.58,588.53"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.14" length="17.40" shape="308.58,588.53 308.35,588.66 303.01,588.31 298.99,584.78 297.40,578.55"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="5.47" length="9.74" shape="303.80,578.55 304.15,581.64 305.19,583.06 306.93,582.79 309.36,580.85"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="8.14" length="23.57" shape="300.60,578.55 299.01,584.78 294.99,588.31 289.65,588.66 284.11,585.38"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="5.47" length="9.74" shape="288.64,580.85 291.07,582.79 292.81,583.06 293.85,581.64 294.20,578.55"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="8.33" length="23.63" shape="288.64,580.85 293.82,584.74 299.00,586.03 304.18,584.74 309.36,580.85"/>
        <lane id=":B2_6_1" index="1" speed="8.33" length="28.79" shape="286.38,583.11 292.69,587.85 299.00,589.43 305.31,587.85 311.62,583.11"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="8.33" length="39.11" shape="10.36,316.15 3.93,307.57 1.79,299.00 3.93,290.43 10.36,281.85"/>
        <lane id=":B3_0_1" index="1" speed="8.33" length="33.95" shape="12.62,313.89 7.04,306.44 5.18,299.00 7.04,291.56 12.62,284.11"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.14" length="6.17" shape="12.62,313.89 9.47,308.58"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.14" length="17.40" shape="9.47,308.58 9.34,308.35 9.69,303.01 13.22,298.99 19.45,297.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.47" length="9.74" shape="19.45,303.80 16.36,304.15 14.94,305.19 15.21,306.93 17.15,309.36"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="8.14" length="23.57" shape="19.45,300.60 13.22,299.01 9.69,294.99 9.34,289.65 12.62,284.11"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="5.47" length="9.74" shape="17.15,288.64 15.21,291.07 14.94,292.81 16.36,293.85 19.45,294.20"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="8.33" length="23.63" shape="17.15,288.64 13.26,293.82 11.97,299.00 13.26,304.18 17.15,309.36"/>
        <lane id=":B3_6_1" index="1" speed="8.33" length="28.79" shape="14.89,286.38 10.15,292.69 8.57,299.00 10.15,305.31 14.89,311.62"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="5.47" length="9.74" shape="294.20,19.45 293.85,16.36 292.81,14.94 291.07,15.21 288.64,17.15"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="8.14" length="23.57" shape="297.40,19.45 298.99,13.22 303.01,9.69 308.35,9.34 313.89,12.62"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="5.47" length="9.74" shape="309.36,17.15 306.93,15.21 305.19,14.94 304.15,16.36 303.80,19.45"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="8.33" length="23.63" shape="309.36,17.15 304.18,13.26 299.00,11.97 293.82,13.26 288.64,17.15"/>
        <lane id=":B4_3_1" index="1" speed="8.33" length="28.79" shape="311.62,14.89 305.31,10.15 299.00,8.57 292.69,10.15 286.38,14.89"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="8.33" length="39.11" shape="281.85,10.36 290.43,3.93 299.00,1.79 307.57,3.93 316.15,10.36"/>
        <lane id=":B4_5_1" index="1" speed="8.33" length="33.95" shape="284.11,12.62 291.56,7.04 299.00,5.18 306.44,7.04 313.89,12.62"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="8.14" length="6.17" shape="284.11,12.62 289.42,9.47"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.14" length="17.40" shape="289.42,9.47 289.65,9.34 294.99,9.69 299.01,13.22 300.60,19.45"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="8.33" length="269.15" shape="309.40,294.20 578.55,294.20"/>
        <lane id="A1B1_1" index="1" speed="8.33" length="269.15" shape="309.40,297.40 578.55,297.40"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="8.33" length="269.15" shape="303.80,309.40 303.80,578.55"/>
        <lane id="A1B2_1" index="1" speed="8.33" length="269.15" shape="300.60,309.40 300.60,578.55"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="8.33" length="269.15" shape="288.60,303.80 19.45,303.80"/>
        <lane id="A1B3_1" index="1" speed="8.33" length="269.15" shape="288.60,300.60 19.45,300.60"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="8.33" length="269.15" shape="294.20,288.60 294.20,19.45"/>
        <lane id="A1B4_1" index="1" speed="8.33" length="269.15" shape="297.40,288.60 297.40,19.45"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="8.33" length="269.15" shape="578.55,303.80 309.40,303.80"/>
        <lane id="B1A1_1" index="1" speed="8.33" length="269.15" shape="578.55,300.60 309.40,300.60"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="8.33" length="383.95" shape="587.64,316.15 316.15,587.64"/>
        <lane id="B1B2_1" index="1" speed="8.33" length="383.95" shape="585.38,313.89 313.89,585.38"/>
    </edge>
    <edge id="B1B4" from="B1" to="B4" priority="-1">
        <lane id="B1B4_0" index="0" speed="8.33" length="383.95" shape="580.85,288.64 309.36,17.15"/>
        <lane id="B1B4_1" index="1" speed="8.33" length="383.95" shape="583.11,286.38 311.62,14.89"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="8.33" length="269.15" shape="294.20,578.55 294.20,309.40"/>
        <lane id="B2A1_1" index="1" speed="8.33" length="269.15" shape="297.40,578.55 297.40,309.40"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="8.33" length="383.95" shape="309.36,580.85 580.85,309.36"/>
        <lane id="B2B1_1" index="1" speed="8.33" length="383.95" shape="311.62,583.11 583.11,311.62"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="8.33" length="383.95" shape="281.85,587.64 10.36,316.15"/>
        <lane id="B2B3_1" index="1" speed="8.33" length="383.95" shape="284.11,585.38 12.62,313.89"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="8.33" length="269.15" shape="19.45,294.20 288.60,294.20"/>
        <lane id="B3A1_1" index="1" speed="8.33" length="269.15" shape="19.45,297.40 288.60,297.40"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="8.33" length="383.95" shape="17.15,309.36 288.64,580.85"/>
        <lane id="B3B2_1" index="1" speed="8.33" length="383.95" shape="14.89,311.62 286.38,583.11"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="8.33" length="383.95" shape="10.36,281.85 281.85,10.36"/>
        <lane id="B3B4_1" index="1" speed="8.33" length="383.95" shape="12.62,284.11 284.11,12.62"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="8.33" length="269.15" shape="303.80,19.45 303.80,288.60"/>
        <lane id="B4A1_1" index="1" speed="8.33" length="269.15" shape="300.60,19.45 300.60,288.60"/>
    </edge>
    <edge id="B4B1" from="B4" to="B1" priority="-1">
        <lane id="B4B1_0" index="0" speed="8.33" length="383.95" shape="316.15,10.36 587.64,281.85"/>
        <lane id="B4B1_1" index="1" speed="8.33" length="383.95" shape="313.89,12.62 585.38,284.11"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="8.33" length="383.95" shape="288.64,17.15 17.15,288.64"/>
        <lane id="B4B3_1" index="1" speed="8.33" length="383.95" shape="286.38,14.89 14.89,286.38"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="26" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="26" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="299.00" y="299.00" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_17_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_18_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_19_0" shape="292.60,309.40 305.40,309.40 305.84,307.18 306.40,306.40 307.18,305.84 308.18,305.51 309.40,305.40 309.40,292.60 307.18,292.16 306.40,291.60 305.84,290.82 305.51,289.82 305.40,288.60 292.60,288.60 292.16,290.82 291.60,291.60 290.82,292.16 289.82,292.49 288.60,292.60 288.60,305.40 290.82,305.84 291.60,306.40 292.16,307.18 292.49,308.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="598.00" y="299.00" incLanes="B4B1_0 B4B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_8_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1" shape="588.77,280.72 579.72,289.77 580.85,291.34 580.84,291.89 580.46,292.29 579.69,292.52 578.55,292.60 578.55,305.40 580.46,305.71 580.84,306.11 580.85,306.66 580.47,307.36 579.72,308.23 588.77,317.28 593.85,311.19 596.90,305.09 597.91,299.00 596.90,292.91 593.85,286.81">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="299.00" y="598.00" incLanes="B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="317.28,588.77 308.23,579.72 306.66,580.85 306.11,580.84 305.71,580.46 305.48,579.69 305.40,578.55 292.60,578.55 292.29,580.46 291.89,580.84 291.34,580.85 290.64,580.47 289.77,579.72 280.72,588.77 286.81,593.85 292.91,596.90 299.00,597.91 305.09,596.90 311.19,593.85">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="299.00" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_8_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1" shape="9.23,317.28 18.28,308.23 17.15,306.66 17.16,306.11 17.54,305.71 18.31,305.48 19.45,305.40 19.45,292.60 17.54,292.29 17.16,291.89 17.15,291.34 17.53,290.64 18.28,289.77 9.23,280.72 4.15,286.81 1.10,292.91 0.09,299.00 1.10,305.09 4.15,311.19">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="299.00" y="0.00" incLanes="A1B4_0 A1B4_1 B1B4_0 B1B4_1 B3B4_0 B3B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_3_0 :B4_3_1 :B4_5_0 :B4_5_1 :B4_8_0" shape="292.60,19.45 305.40,19.45 305.71,17.54 306.11,17.16 306.66,17.15 307.36,17.53 308.23,18.28 317.28,9.23 311.19,4.15 305.09,1.10 299.00,0.09 292.91,1.10 286.81,4.15 280.72,9.23 289.77,18.28 291.34,17.15 291.89,17.16 292.29,17.54 292.52,18.31">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>

    <junction id=":A1_16_0" type="internal" x="298.11" y="304.44" incLanes=":A1_3_0 B4A1_0 B4A1_1" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="304.44" y="299.89" incLanes=":A1_7_0 B3A1_0 B3A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1"/>
    <junction id=":A1_18_0" type="internal" x="299.89" y="293.56" incLanes=":A1_11_0 B2A1_0 B2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_19_0" type="internal" x="293.56" y="298.11" incLanes=":A1_15_0 B1A1_0 B1A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0"/>
    <junction id=":B1_8_0" type="internal" x="588.53" y="289.42" incLanes=":B1_2_0 B2B1_0 B2B1_1" intLanes=":B1_4_0 :B1_6_0 :B1_6_1"/>
    <junction id=":B2_8_0" type="internal" x="308.58" y="588.53" incLanes=":B2_2_0 B3B2_0 B3B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":B3_8_0" type="internal" x="9.47" y="308.58" incLanes=":B3_2_0 B4B3_0 B4B3_1" intLanes=":B3_4_0 :B3_6_0 :B3_6_1"/>
    <junction id=":B4_8_0" type="internal" x="289.42" y="9.47" incLanes=":B4_7_0 B1B4_0 B1B4_1" intLanes=":B4_1_0 :B4_3_0 :B4_3_1"/>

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
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1B4" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B3" fromLane="0" toLane="1" via=":A1_18_0" dir="l" state="m"/>
    <connection from=":A1_18" to="A1B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1B2" fromLane="0" toLane="1" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1B2" fromLane="0" toLane="1" dir="l" state="M"/>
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
