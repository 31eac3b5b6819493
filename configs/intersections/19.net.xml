<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:23.487723+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="4"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="396.4"/>
    </spider_network>

    <output>
        <output-file value="19.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="16.67"/>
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

    <location netOffset="396.40,396.40" convBoundary="0.00,0.00,792.80,792.80" origBoundary="-396.40,-396.40,396.40,396.40" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="391.60,406.80 391.25,404.35 390.20,402.60 388.45,401.55 386.00,401.20"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="16.67" length="20.80" shape="391.60,406.80 391.60,386.00"/>
        <lane id=":A1_1_1" index="1" speed="16.67" length="20.80" shape="394.80,406.80 394.80,386.00"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.26" length="5.01" shape="394.80,406.80 395.51,401.84"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="9.26" length="14.34" shape="395.51,401.84 395.55,401.55 397.80,397.80 401.55,395.55 406.80,394.80"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="406.80,401.20 404.35,401.55 402.60,402.60 401.55,404.35 401.20,406.80"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="16.67" length="20.80" shape="406.80,401.20 386.00,401.20"/>
        <lane id=":A1_5_1" index="1" speed="16.67" length="20.80" shape="406.80,398.00 386.00,398.00"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="9.26" length="5.01" shape="406.80,398.00 401.84,397.29"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="9.26" length="14.34" shape="401.84,397.29 401.55,397.25 397.80,395.00 395.55,391.25 394.80,386.00"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="401.20,386.00 401.55,388.45 402.60,390.20 404.35,391.25 406.80,391.60"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="16.67" length="20.80" shape="401.20,386.00 401.20,406.80"/>
        <lane id=":A1_9_1" index="1" speed="16.67" length="20.80" shape="398.00,386.00 398.00,406.80"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.26" length="5.01" shape="398.00,386.00 397.29,390.96"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="9.26" length="14.34" shape="397.29,390.96 397.25,391.25 395.00,395.00 391.25,397.25 386.00,398.00"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="386.00,391.60 388.45,391.25 390.20,390.20 391.25,388.45 391.60,386.00"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="16.67" length="20.80" shape="386.00,391.60 406.80,391.60"/>
        <lane id=":A1_13_1" index="1" speed="16.67" length="20.80" shape="386.00,394.80 406.80,394.80"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="9.26" length="5.01" shape="386.00,394.80 390.96,395.51"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="9.26" length="14.34" shape="390.96,395.51 391.25,395.55 395.00,397.80 397.25,401.55 398.00,406.80"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="12.99" length="39.11" shape="782.44,379.25 788.87,387.83 791.01,396.40 788.87,404.97 782.44,413.55"/>
        <lane id=":B1_0_1" index="1" speed="12.13" length="33.95" shape="780.18,381.51 785.76,388.96 787.62,396.40 785.76,403.84 780.18,411.29"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.14" length="6.17" shape="780.18,381.51 783.33,386.82"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.14" length="17.40" shape="783.33,386.82 783.46,387.05 783.11,392.39 779.58,396.41 773.35,398.00"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="5.47" length="9.74" shape="773.35,391.60 776.44,391.25 777.86,390.21 777.59,388.47 775.65,386.04"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="8.14" length="23.57" shape="773.35,394.80 779.58,396.39 783.11,400.41 783.46,405.75 780.18,411.29"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="5.47" length="9.74" shape="775.65,406.76 777.59,404.33 777.86,402.59 776.44,401.55 773.35,401.20"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="10.18" length="23.63" shape="775.65,406.76 779.54,401.58 780.83,396.40 779.54,391.22 775.65,386.04"/>
        <lane id=":B1_6_1" index="1" speed="11.20" length="28.79" shape="777.91,409.02 782.65,402.71 784.23,396.40 782.65,390.09 777.91,383.78"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="12.99" length="39.11" shape="413.55,782.44 404.97,788.87 396.40,791.01 387.83,788.87 379.25,782.44"/>
        <lane id=":B2_0_1" index="1" speed="12.13" length="33.95" shape="411.29,780.18 403.84,785.76 396.40,787.62 388.96,785.76 381.51,780.18"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.14" length="6.17" shape="411.29,780.18 405.98,783.33"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.14" length="17.40" shape="405.98,783.33 405.75,783.46 400.41,783.11 396.39,779.58 394.80,773.35"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="5.47" length="9.74" shape="401.20,773.35 401.55,776.44 402.59,777.86 404.33,777.59 406.76,775.65"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="8.14" length="23.57" shape="398.00,773.35 396.41,779.58 392.39,783.11 387.05,783.46 381.51,780.18"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="5.47" length="9.74" shape="386.04,775.65 388.47,777.59 390.21,777.86 391.25,776.44 391.60,773.35"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="10.18" length="23.63" shape="386.04,775.65 391.22,779.54 396.40,780.83 401.58,779.54 406.76,775.65"/>
        <lane id=":B2_6_1" index="1" speed="11.20" length="28.79" shape="383.78,777.91 390.09,782.65 396.40,784.23 402.71,782.65 409.02,777.91"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="12.99" length="39.11" shape="10.36,413.55 3.93,404.97 1.79,396.40 3.93,387.83 10.36,379.25"/>
        <lane id=":B3_0_1" index="1" speed="12.13" length="33.95" shape="12.62,411.29 7.04,403.84 5.18,396.40 7.04,388.96 12.62,381.51"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.14" length="6.17" shape="12.62,411.29 9.47,405.98"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.14" length="17.40" shape="9.47,405.98 9.34,405.75 9.69,400.41 13.22,396.39 19.45,394.80"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.47" length="9.74" shape="19.45,401.20 16.36,401.55 14.94,402.59 15.21,404.33 17.15,406.76"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="8.14" length="23.57" shape="19.45,398.00 13.22,396.41 9.69,392.39 9.34,387.05 12.62,381.51"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="5.47" length="9.74" shape="17.15,386.04 15.21,388.47 14.94,390.21 16.36,391.25 19.45,391.60"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="10.18" length="23.63" shape="17.15,386.04 13.26,391.22 11.97,396.40 13.26,401.58 17.15,406.76"/>
        <lane id=":B3_6_1" index="1" speed="11.20" length="28.79" shape="14.89,383.78 10.15,390.09 8.57,396.40 10.15,402.71 14.89,409.02"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="5.47" length="9.74" shape="391.60,19.45 391.25,16.36 390.21,14.94 388.47,15.21 386.04,17.15"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="8.14" length="23.57" shape="394.80,19.45 396.39,13.22 400.41,9.69 405.75,9.34 411.29,12.62"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="5.47" length="9.74" shape="406.76,17.15 404.33,15.21 402.59,14.94 401.55,16.36 401.20,19.45"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="10.18" length="23.63" shape="406.76,17.15 401.58,13.26 396.40,11.97 391.22,13.26 386.04,17.15"/>
        <lane id=":B4_3_1" index="1" speed="11.20" length="28.79" shape="409.02,14.89 402.71,10.15 396.40,8.57 390.09,10.15 383.78,14.89"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="12.99" length="39.11" shape="379.25,10.36 387.83,3.93 396.40,1.79 404.97,3.93 413.55,10.36"/>
        <lane id=":B4_5_1" index="1" speed="12.13" length="33.95" shape="381.51,12.62 388.96,7.04 396.40,5.18 403.84,7.04 411.29,12.62"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="8.14" length="6.17" shape="381.51,12.62 386.82,9.47"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.14" length="17.40" shape="386.82,9.47 387.05,9.34 392.39,9.69 396.41,13.22 398.00,19.45"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="16.67" length="366.55" shape="406.80,391.60 773.35,391.60"/>
        <lane id="A1B1_1" index="1" speed="16.67" length="366.55" shape="406.80,394.80 773.35,394.80"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="16.67" length="366.55" shape="401.20,406.80 401.20,773.35"/>
        <lane id="A1B2_1" index="1" speed="16.67" length="366.55" shape="398.00,406.80 398.00,773.35"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="16.67" length="366.55" shape="386.00,401.20 19.45,401.20"/>
        <lane id="A1B3_1" index="1" speed="16.67" length="366.55" shape="386.00,398.00 19.45,398.00"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="16.67" length="366.55" shape="391.60,386.00 391.60,19.45"/>
        <lane id="A1B4_1" index="1" speed="16.67" length="366.55" shape="394.80,386.00 394.80,19.45"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="16.67" length="366.55" shape="773.35,401.20 406.80,401.20"/>
        <lane id="B1A1_1" index="1" speed="16.67" length="366.55" shape="773.35,398.00 406.80,398.00"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="16.67" length="521.69" shape="782.44,413.55 413.55,782.44"/>
        <lane id="B1B2_1" index="1" speed="16.67" length="521.69" shape="780.18,411.29 411.29,780.18"/>
    </edge>
    <edge id="B1B4" from="B1" to="B4" priority="-1">
        <lane id="B1B4_0" index="0" speed="16.67" length="521.69" shape="775.65,386.04 406.76,17.15"/>
        <lane id="B1B4_1" index="1" speed="16.67" length="521.69" shape="777.91,383.78 409.02,14.89"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="16.67" length="366.55" shape="391.60,773.35 391.60,406.80"/>
        <lane id="B2A1_1" index="1" speed="16.67" length="366.55" shape="394.80,773.35 394.80,406.80"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="16.67" length="521.69" shape="406.76,775.65 775.65,406.76"/>
        <lane id="B2B1_1" index="1" speed="16.67" length="521.69" shape="409.02,777.91 777.91,409.02"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="16.67" length="521.69" shape="379.25,782.44 10.36,413.55"/>
        <lane id="B2B3_1" index="1" speed="16.67" length="521.69" shape="381.51,780.18 12.62,411.29"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="16.67" length="366.55" shape="19.45,391.60 386.00,391.60"/>
        <lane id="B3A1_1" index="1" speed="16.67" length="366.55" shape="19.45,394.80 386.00,394.80"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="16.67" length="521.69" shape="17.15,406.76 386.04,775.65"/>
        <lane id="B3B2_1" index="1" speed="16.67" length="521.69" shape="14.89,409.02 383.78,777.91"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="16.67" length="521.69" shape="10.36,379.25 379.25,10.36"/>
        <lane id="B3B4_1" index="1" speed="16.67" length="521.69" shape="12.62,381.51 381.51,12.62"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="16.67" length="366.55" shape="401.20,19.45 401.20,386.00"/>
        <lane id="B4A1_1" index="1" speed="16.67" length="366.55" shape="398.00,19.45 398.00,386.00"/>
    </edge>
    <edge id="B4B1" from="B4" to="B1" priority="-1">
        <lane id="B4B1_0" index="0" speed="16.67" length="521.69" shape="413.55,10.36 782.44,379.25"/>
        <lane id="B4B1_1" index="1" speed="16.67" length="521.69" shape="411.29,12.62 780.18,381.51"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="16.67" length="521.69" shape="386.04,17.15 17.15,386.04"/>
        <lane id="B4B3_1" index="1" speed="16.67" length="521.69" shape="383.78,14.89 14.89,383.78"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="26" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="26" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="396.40" y="396.40" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_17_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_18_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_19_0" shape="390.00,406.80 402.80,406.80 403.24,404.58 403.80,403.80 404.58,403.24 405.58,402.91 406.80,402.80 406.80,390.00 404.58,389.56 403.80,389.00 403.24,388.22 402.91,387.22 402.80,386.00 390.00,386.00 389.56,388.22 389.00,389.00 388.22,389.56 387.22,389.89 386.00,390.00 386.00,402.80 388.22,403.24 389.00,403.80 389.56,404.58 389.89,405.58">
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
    <junction id="B1" type="priority" x="792.80" y="396.40" incLanes="B4B1_0 B4B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_8_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1" shape="783.57,378.12 774.52,387.17 775.65,388.74 775.64,389.29 775.26,389.69 774.49,389.92 773.35,390.00 773.35,402.80 775.26,403.11 775.64,403.51 775.65,404.06 775.27,404.76 774.52,405.63 783.57,414.68 788.65,408.59 791.70,402.49 792.71,396.40 791.70,390.31 788.65,384.21">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="396.40" y="792.80" incLanes="B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="414.68,783.57 405.63,774.52 404.06,775.65 403.51,775.64 403.11,775.26 402.88,774.49 402.80,773.35 390.00,773.35 389.69,775.26 389.29,775.64 388.74,775.65 388.04,775.27 387.17,774.52 378.12,783.57 384.21,788.65 390.31,791.70 396.40,792.71 402.49,791.70 408.59,788.65">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="396.40" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_8_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1" shape="9.23,414.68 18.28,405.63 17.15,404.06 17.16,403.51 17.54,403.11 18.31,402.88 19.45,402.80 19.45,390.00 17.54,389.69 17.16,389.29 17.15,388.74 17.53,388.04 18.28,387.17 9.23,378.12 4.15,384.21 1.10,390.31 0.09,396.40 1.10,402.49 4.15,408.59">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="396.40" y="0.00" incLanes="A1B4_0 A1B4_1 B1B4_0 B1B4_1 B3B4_0 B3B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_3_0 :B4_3_1 :B4_5_0 :B4_5_1 :B4_8_0" shape="390.00,19.45 402.80,19.45 403.11,17.54 403.51,17.16 404.06,17.15 404.76,17.53 405.63,18.28 414.68,9.23 408.59,4.15 402.49,1.10 396.40,0.09 390.31,1.10 384.21,4.15 378.12,9.23 387.17,18.28 388.74,17.15 389.29,17.16 389.69,17.54 389.92,18.31">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>

    <junction id=":A1_16_0" type="internal" x="395.51" y="401.84" incLanes=":A1_3_0 B4A1_0 B4A1_1" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="401.84" y="397.29" incLanes=":A1_7_0 B3A1_0 B3A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1"/>
    <junction id=":A1_18_0" type="internal" x="397.29" y="390.96" incLanes=":A1_11_0 B2A1_0 B2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_19_0" type="internal" x="390.96" y="395.51" incLanes=":A1_15_0 B1A1_0 B1A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0"/>
    <junction id=":B1_8_0" type="internal" x="783.33" y="386.82" incLanes=":B1_2_0 B2B1_0 B2B1_1" intLanes=":B1_4_0 :B1_6_0 :B1_6_1"/>
    <junction id=":B2_8_0" type="internal" x="405.98" y="783.33" incLanes=":B2_2_0 B3B2_0 B3B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":B3_8_0" type="internal" x="9.47" y="405.98" incLanes=":B3_2_0 B4B3_0 B4B3_1" intLanes=":B3_4_0 :B3_6_0 :B3_6_1"/>
    <junction id=":B4_8_0" type="internal" x="386.82" y="9.47" incLanes=":B4_7_0 B1B4_0 B1B4_1" intLanes=":B4_1_0 :B4_3_0 :B4_3_1"/>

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
