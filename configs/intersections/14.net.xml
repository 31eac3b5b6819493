<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:22.002112+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="5"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="195.6"/>
    </spider_network>

    <output>
        <output-file value="14.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="11.11"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="23"/>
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

    <location netOffset="158.24,186.03" convBoundary="0.00,0.00,353.84,372.05" origBoundary="-158.24,-186.03,195.60,186.03" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.93" length="9.10" shape="157.63,199.70 156.48,197.34 154.94,196.18 153.01,196.22 150.70,197.44"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="11.11" length="21.96" shape="157.63,199.70 155.50,193.81 153.22,189.68 150.00,186.23 145.06,182.38"/>
        <lane id=":A1_1_1" index="1" speed="11.11" length="23.91" shape="160.68,198.71 158.36,192.57 155.68,187.89 152.06,183.89 146.94,179.80"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="11.11" length="26.44" shape="160.68,198.71 158.46,191.92 156.84,185.54 156.37,179.16 157.63,172.36"/>
        <lane id=":A1_3_1" index="1" speed="11.11" length="26.44" shape="160.68,198.71 158.94,192.07 158.36,186.03 158.94,179.99 160.68,173.35"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.89" length="22.01" shape="160.68,198.71 159.59,192.46 160.95,188.00 164.77,185.32 171.05,184.43"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="5.93" length="9.09" shape="171.05,190.83 168.46,191.20 166.88,192.30 166.31,194.15 166.76,196.73"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="11.11" length="21.96" shape="171.05,190.83 164.79,191.04 160.16,191.93 155.89,193.93 150.70,197.44"/>
        <lane id=":A1_7_1" index="1" speed="11.11" length="23.91" shape="171.05,187.63 164.49,187.93 159.22,189.04 154.30,191.24 148.82,194.85"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="11.11" length="26.44" shape="171.05,187.63 163.91,187.64 157.34,187.21 151.12,185.68 145.06,182.38"/>
        <lane id=":A1_9_1" index="1" speed="11.11" length="26.44" shape="171.05,187.63 164.20,187.23 158.28,185.92 152.71,183.50 146.94,179.80"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="8.89" length="22.01" shape="171.05,187.63 164.77,186.74 160.95,184.06 159.59,179.60 160.68,173.35"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="5.93" length="9.09" shape="166.76,175.33 166.31,177.91 166.88,179.76 168.46,180.86 171.05,181.23"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="11.11" length="21.96" shape="166.76,175.33 165.03,181.35 164.45,186.03 165.03,190.71 166.76,196.73"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="11.11" length="26.83" shape="166.76,175.33 164.09,181.97 160.61,187.75 156.19,192.84 150.70,197.44"/>
        <lane id=":A1_14_1" index="1" speed="11.11" length="26.83" shape="163.72,174.34 161.23,180.73 158.14,185.96 154.12,190.51 148.82,194.85"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="8.89" length="22.01" shape="163.72,174.34 160.93,180.04 157.20,182.84 152.54,182.76 146.94,179.80"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="5.93" length="9.10" shape="150.70,174.62 153.01,175.84 154.94,175.88 156.48,174.72 157.63,172.36"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="11.11" length="21.96" shape="150.70,174.62 155.89,178.13 160.16,180.13 164.79,181.02 171.05,181.23"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="11.11" length="26.83" shape="150.70,174.62 156.19,179.22 160.61,184.31 164.09,190.09 166.76,196.73"/>
        <lane id=":A1_19_1" index="1" speed="11.11" length="26.83" shape="148.82,177.21 154.12,181.55 158.14,186.10 161.23,191.33 163.72,197.72"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="8.89" length="22.01" shape="148.82,177.21 153.37,181.62 154.89,186.03 153.37,190.44 148.82,194.85"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="5.93" length="9.09" shape="145.06,189.68 146.94,187.85 147.57,186.03 146.94,184.21 145.06,182.38"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="11.11" length="21.96" shape="145.06,189.68 150.00,185.83 153.22,182.38 155.50,178.26 157.63,172.36"/>
        <lane id=":A1_23_1" index="1" speed="11.11" length="23.91" shape="146.94,192.26 152.06,188.17 155.68,184.17 158.36,179.49 160.68,173.35"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" speed="11.11" length="26.44" shape="146.94,192.26 152.71,188.06 158.28,184.54 164.20,182.13 171.05,181.23"/>
        <lane id=":A1_25_1" index="1" speed="11.11" length="26.44" shape="146.94,192.26 152.71,188.56 158.28,186.14 164.20,184.83 171.05,184.43"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" speed="8.89" length="22.01" shape="146.94,192.26 152.54,189.30 157.20,189.22 160.93,192.02 163.72,197.72"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="11.11" length="34.96" shape="347.99,169.81 352.41,177.92 353.88,186.03 352.41,194.14 347.99,202.25"/>
        <lane id=":B1_0_1" index="1" speed="11.11" length="30.90" shape="345.40,171.69 349.31,178.86 350.61,186.03 349.31,193.20 345.40,200.37"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.82" length="11.10" shape="345.40,171.69 349.24,178.66 349.19,181.81"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.82" length="14.78" shape="349.19,181.81 349.16,183.65 345.17,186.63 337.28,187.63"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="5.57" length="9.38" shape="337.28,181.23 340.14,180.87 341.59,179.79 341.61,177.98 340.22,175.45"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="8.82" length="25.88" shape="337.28,184.43 345.17,185.43 349.16,188.41 349.24,193.40 345.40,200.37"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="5.57" length="9.38" shape="340.22,196.61 341.61,194.08 341.59,192.27 340.14,191.19 337.28,190.83"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="11.11" length="22.79" shape="340.22,196.61 343.10,191.32 344.06,186.03 343.10,180.74 340.22,175.45"/>
        <lane id=":B1_6_1" index="1" speed="11.11" length="26.85" shape="342.81,198.49 346.21,192.26 347.34,186.03 346.21,179.80 342.81,173.57"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="11.11" length="34.96" shape="232.31,361.47 225.96,368.18 218.70,372.09 210.53,373.19 201.46,371.50"/>
        <lane id=":B2_0_1" index="1" speed="11.11" length="30.90" shape="229.72,359.59 224.11,365.52 217.69,368.98 210.47,369.95 202.45,368.45"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.82" length="11.10" shape="229.72,359.59 224.27,365.39 221.27,366.32"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.82" length="14.78" shape="221.27,366.32 219.51,366.86 215.44,364.00 212.05,356.79"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="5.57" length="9.38" shape="218.14,354.82 219.36,357.43 220.84,358.47 222.57,357.93 224.54,355.83"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="8.82" length="25.88" shape="215.09,355.81 216.59,363.62 214.98,368.34 210.26,369.95 202.45,368.45"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="5.57" length="9.38" shape="204.42,362.37 207.26,362.91 208.96,362.32 209.55,360.62 209.01,357.78"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="11.11" length="22.79" shape="204.42,362.37 210.34,363.47 215.67,362.75 220.40,360.21 224.54,355.83"/>
        <lane id=":B2_6_1" index="1" speed="11.11" length="26.85" shape="203.43,365.41 210.41,366.71 216.68,365.87 222.25,362.86 227.13,357.71"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="11.11" length="34.96" shape="14.27,310.68 5.93,306.72 -0.03,301.02 -3.61,293.60 -4.80,284.44"/>
        <lane id=":B3_0_1" index="1" speed="11.11" length="30.90" shape="15.26,307.64 7.88,304.14 2.61,299.10 -0.55,292.54 -1.60,284.44"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.82" length="11.10" shape="15.26,307.64 8.05,304.25 6.24,301.68"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.82" length="14.78" shape="6.24,301.68 5.19,300.18 6.66,295.42 12.46,289.97"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.57" length="9.38" shape="16.22,295.15 14.12,297.12 13.58,298.85 14.62,300.32 17.23,301.55"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="8.82" length="25.88" shape="14.34,292.56 7.37,296.40 2.38,296.32 -0.60,292.33 -1.60,284.44"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="5.57" length="9.38" shape="4.80,284.44 5.16,287.30 6.24,288.75 8.05,288.77 10.58,287.38"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="11.11" length="22.79" shape="4.80,284.44 5.58,290.41 7.91,295.25 11.79,298.97 17.23,301.55"/>
        <lane id=":B3_6_1" index="1" speed="11.11" length="26.85" shape="1.60,284.44 2.52,291.47 5.26,297.18 9.84,301.55 16.24,304.60"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="11.11" length="34.96" shape="-4.80,87.62 -3.61,78.46 -0.03,71.04 5.92,65.34 14.27,61.38"/>
        <lane id=":B4_0_1" index="1" speed="11.11" length="30.90" shape="-1.60,87.62 -0.55,79.52 2.61,72.96 7.88,67.92 15.26,64.42"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="8.82" length="11.10" shape="-1.60,87.62 -0.60,79.73 1.28,77.21"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.82" length="14.78" shape="1.28,77.21 2.38,75.74 7.37,75.66 14.34,79.50"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="5.57" length="9.38" shape="10.58,84.68 8.05,83.29 6.24,83.31 5.16,84.76 4.80,87.62"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="8.82" length="25.88" shape="12.46,82.09 6.66,76.64 5.19,71.88 8.05,67.81 15.26,64.42"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="5.57" length="9.38" shape="17.23,70.51 14.62,71.74 13.58,73.21 14.12,74.94 16.22,76.91"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="11.11" length="22.79" shape="17.23,70.51 11.79,73.09 7.91,76.81 5.58,81.65 4.80,87.62"/>
        <lane id=":B4_6_1" index="1" speed="11.11" length="26.85" shape="16.24,67.46 9.84,70.51 5.26,74.88 2.52,80.59 1.60,87.62"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.57" length="9.38" shape="224.54,16.22 222.57,14.12 220.84,13.58 219.36,14.62 218.14,17.23"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="11.11" length="22.79" shape="224.54,16.22 220.40,11.84 215.67,9.30 210.34,8.58 204.42,9.68"/>
        <lane id=":B5_1_1" index="1" speed="11.11" length="26.85" shape="227.13,14.34 222.25,9.19 216.68,6.19 210.41,5.34 203.43,6.64"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="11.11" length="34.96" shape="201.46,0.55 210.53,-1.14 218.70,-0.04 225.96,3.87 232.31,10.58"/>
        <lane id=":B5_3_1" index="1" speed="11.11" length="30.90" shape="202.44,3.60 210.47,2.10 217.69,3.07 224.11,6.53 229.72,12.46"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="8.82" length="11.10" shape="202.44,3.60 210.26,2.10 213.24,3.12"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="8.82" length="14.78" shape="213.24,3.12 214.98,3.71 216.59,8.43 215.09,16.25"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="5.57" length="9.38" shape="209.01,14.27 209.55,11.43 208.96,9.73 207.26,9.14 204.42,9.68"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="8.82" length="25.88" shape="212.05,15.26 215.44,8.05 219.51,5.19 224.27,6.66 229.72,12.46"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="11.11" length="166.23" shape="171.05,181.23 337.28,181.23"/>
        <lane id="A1B1_1" index="1" speed="11.11" length="166.23" shape="171.05,184.43 337.28,184.43"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="11.11" length="166.23" shape="166.76,196.73 218.14,354.82"/>
        <lane id="A1B2_1" index="1" speed="11.11" length="166.23" shape="163.72,197.72 215.09,355.81"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="11.11" length="166.23" shape="150.70,197.44 16.22,295.15"/>
        <lane id="A1B3_1" index="1" speed="11.11" length="166.23" shape="148.82,194.85 14.34,292.56"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="11.11" length="166.23" shape="145.06,182.38 10.58,84.68"/>
        <lane id="A1B4_1" index="1" speed="11.11" length="166.23" shape="146.94,179.80 12.46,82.09"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="11.11" length="166.23" shape="157.63,172.36 209.01,14.27"/>
        <lane id="A1B5_1" index="1" speed="11.11" length="166.23" shape="160.68,173.35 212.05,15.26"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="11.11" length="166.23" shape="337.28,190.83 171.05,190.83"/>
        <lane id="B1A1_1" index="1" speed="11.11" length="166.23" shape="337.28,187.63 171.05,187.63"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="11.11" length="196.81" shape="347.99,202.25 232.31,361.47"/>
        <lane id="B1B2_1" index="1" speed="11.11" length="196.81" shape="345.40,200.37 229.72,359.59"/>
    </edge>
    <edge id="B1B5" from="B1" to="B5" priority="-1">
        <lane id="B1B5_0" index="0" speed="11.11" length="196.82" shape="340.22,175.45 224.54,16.22"/>
        <lane id="B1B5_1" index="1" speed="11.11" length="196.82" shape="342.81,173.57 227.13,14.34"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="11.11" length="166.23" shape="209.01,357.78 157.63,199.70"/>
        <lane id="B2A1_1" index="1" speed="11.11" length="166.23" shape="212.05,356.79 160.68,198.71"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="11.11" length="196.81" shape="224.54,355.83 340.22,196.61"/>
        <lane id="B2B1_1" index="1" speed="11.11" length="196.81" shape="227.13,357.71 342.81,198.49"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="11.11" length="196.82" shape="201.46,371.50 14.27,310.68"/>
        <lane id="B2B3_1" index="1" speed="11.11" length="196.82" shape="202.45,368.45 15.26,307.64"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="11.11" length="166.23" shape="10.58,287.38 145.06,189.68"/>
        <lane id="B3A1_1" index="1" speed="11.11" length="166.23" shape="12.46,289.97 146.94,192.26"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="11.11" length="196.82" shape="17.23,301.55 204.42,362.37"/>
        <lane id="B3B2_1" index="1" speed="11.11" length="196.82" shape="16.24,304.60 203.43,365.41"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="11.11" length="196.82" shape="-4.80,284.44 -4.80,87.62"/>
        <lane id="B3B4_1" index="1" speed="11.11" length="196.82" shape="-1.60,284.44 -1.60,87.62"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="11.11" length="166.23" shape="16.22,76.91 150.70,174.62"/>
        <lane id="B4A1_1" index="1" speed="11.11" length="166.23" shape="14.34,79.50 148.82,177.21"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="11.11" length="196.82" shape="4.80,87.62 4.80,284.44"/>
        <lane id="B4B3_1" index="1" speed="11.11" length="196.82" shape="1.60,87.62 1.60,284.44"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="11.11" length="196.82" shape="14.27,61.38 201.46,0.55"/>
        <lane id="B4B5_1" index="1" speed="11.11" length="196.82" shape="15.26,64.42 202.44,3.60"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="11.11" length="166.23" shape="218.14,17.23 166.76,175.33"/>
        <lane id="B5A1_1" index="1" speed="11.11" length="166.23" shape="215.09,16.25 163.72,174.34"/>
    </edge>
    <edge id="B5B1" from="B5" to="B1" priority="-1">
        <lane id="B5B1_0" index="0" speed="11.11" length="196.82" shape="232.31,10.58 347.99,169.81"/>
        <lane id="B5B1_1" index="1" speed="11.11" length="196.82" shape="229.72,12.46 345.40,171.69"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="11.11" length="196.82" shape="204.42,9.68 17.23,70.51"/>
        <lane id="B5B4_1" index="1" speed="11.11" length="196.82" shape="203.43,6.64 16.24,67.46"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="23" state="GGGGGGrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="23" state="rrrrrrGGGGGGrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrrryyyyyyrrrrrrrrrrrrrrrr"/>
        <phase duration="23" state="rrrrrrrrrrrrGGGGGrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrryyyyyrrrrrrrrrrr"/>
        <phase duration="23" state="rrrrrrrrrrrrrrrrrGGGGGrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrrryyyyyrrrrrr"/>
        <phase duration="23" state="rrrrrrrrrrrrrrrrrrrrrrGGGGGG"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrrrrrrrryyyyyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="158.24" y="186.03" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B5A1_0 B5A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_3_0 :A1_3_1 :A1_5_0 :A1_6_0 :A1_7_0 :A1_7_1 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_14_1 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_19_1 :A1_21_0 :A1_22_0 :A1_23_0 :A1_23_1 :A1_25_0 :A1_25_1 :A1_27_0" shape="156.11,200.19 168.29,196.23 168.04,194.12 168.36,193.38 168.96,192.85 169.86,192.54 171.05,192.43 171.05,179.63 168.96,179.21 168.36,178.68 168.04,177.94 168.02,176.99 168.29,175.83 156.11,171.87 155.07,173.72 154.38,174.14 153.57,174.21 152.66,173.94 151.64,173.32 144.12,183.68 145.55,185.25 145.73,186.03 145.55,186.81 145.01,187.60 144.12,188.38 151.64,198.74 153.57,197.85 154.38,197.92 155.07,198.34 155.64,199.09">
        <request index="0"  response="0000000000000000000000000000" foes="0000000000001100000110000000" cont="0"/>
        <request index="1"  response="0000000000000000000000000000" foes="1111111000011100011110000000" cont="0"/>
        <request index="2"  response="0000000000000000000000000000" foes="1111111000011100011110000000" cont="0"/>
        <request index="3"  response="0000000110000000000000000000" foes="1111100111111100111110000000" cont="0"/>
        <request index="4"  response="0000000110000000000000000000" foes="1111100111111100111110000000" cont="0"/>
        <request index="5"  response="0000000110000000000000000000" foes="1110000110000010111110000000" cont="0"/>
        <request index="6"  response="0000000110000000000000000000" foes="0000000110000010000000000000" cont="0"/>
        <request index="7"  response="0000001110001100000000111111" foes="1000001110001110000000111111" cont="0"/>
        <request index="8"  response="0000001110001100000000111111" foes="1000001110001110000000111111" cont="0"/>
        <request index="9"  response="0110001110000000000000111110" foes="0111111110011110000000111110" cont="0"/>
        <request index="10" response="0110001110000000000000111110" foes="0111111110011110000000111110" cont="0"/>
        <request index="11" response="0111100001001100000000111000" foes="0111100001011110000000111000" cont="0"/>
        <request index="12" response="0110000001000000000000000000" foes="0110000001000000000000000000" cont="0"/>
        <request index="13" response="0110000111000000111111100000" foes="0110000111000000111111100000" cont="0"/>
        <request index="14" response="0000001111000000011000011111" foes="1110001111000000111110011111" cont="0"/>
        <request index="15" response="0000001111000000011000011111" foes="1110001111000000111110011111" cont="0"/>
        <request index="16" response="0001101111000000111000011110" foes="0001101111000000111000011110" cont="0"/>
        <request index="17" response="0000000000000000000000011000" foes="0001100000000000000000011000" cont="0"/>
        <request index="18" response="0000000000000000000000011000" foes="0111100000011111100000011000" cont="0"/>
        <request index="19" response="0000000000000000000000000000" foes="1111100000011110011111111000" cont="0"/>
        <request index="20" response="0000000000000000000000000000" foes="1111100000011110011111111000" cont="0"/>
        <request index="21" response="0000000000000000000000000110" foes="1111100000011100011110000110" cont="0"/>
        <request index="22" response="0000000000000000011000000110" foes="0000000000000000011000000110" cont="0"/>
        <request index="23" response="0000001111100000011000011110" foes="0000001111110000111000011110" cont="0"/>
        <request index="24" response="0000001111100000011000011110" foes="0000001111110000111000011110" cont="0"/>
        <request index="25" response="0000001111001100000000111110" foes="0000001111001111111000111110" cont="0"/>
        <request index="26" response="0000001111001100000000111110" foes="0000001111001111111000111110" cont="0"/>
        <request index="27" response="0000001110001100000110111110" foes="0000001110001100000110111110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="353.84" y="186.03" incLanes="B5B1_0 B5B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_8_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1" shape="349.28,168.87 338.93,176.39 339.79,178.19 339.69,178.82 339.24,179.27 338.44,179.54 337.28,179.63 337.28,192.43 339.24,192.79 339.69,193.24 339.79,193.87 339.54,194.68 338.93,195.67 349.28,203.19 352.75,197.47 354.82,191.75 355.52,186.03 354.82,180.31 352.75,174.59">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="218.69" y="372.05" incLanes="B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="233.60,362.41 223.25,354.89 221.80,356.27 221.17,356.37 220.61,356.08 220.10,355.39 219.66,354.32 207.49,358.28 207.75,360.25 207.46,360.82 206.89,361.11 206.05,361.12 204.92,360.85 200.96,373.02 207.47,374.55 213.55,374.75 219.21,373.65 224.43,371.22 229.23,367.48">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="301.00" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_8_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1" shape="13.77,312.20 17.73,300.03 15.97,299.08 15.68,298.52 15.78,297.89 16.28,297.20 17.16,296.44 9.64,286.09 7.84,286.95 7.21,286.85 6.76,286.40 6.49,285.60 6.40,284.44 -6.40,284.44 -5.84,291.10 -4.16,296.95 -1.36,301.99 2.57,306.21 7.61,309.61">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="0.00" y="71.06" incLanes="B3B4_0 B3B4_1 A1B4_0 A1B4_1 B5B4_0 B5B4_1" intLanes=":B4_0_0 :B4_0_1 :B4_8_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_6_1" shape="-6.40,87.62 6.40,87.62 6.76,85.66 7.21,85.21 7.84,85.11 8.65,85.36 9.64,85.97 17.16,75.62 15.78,74.17 15.68,73.54 15.97,72.98 16.66,72.47 17.73,72.03 13.77,59.86 7.61,62.45 2.57,65.85 -1.36,70.07 -4.16,75.11 -5.84,80.96">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="218.69" y="0.00" incLanes="B1B5_0 B1B5_1 B4B5_0 B4B5_1 A1B5_0 A1B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_3_0 :B5_3_1 :B5_8_0 :B5_6_0 :B5_7_0" shape="223.25,17.16 233.60,9.64 229.23,4.58 224.43,0.83 219.21,-1.59 213.55,-2.70 207.47,-2.50 200.96,-0.97 204.92,11.20 206.89,10.94 207.46,11.23 207.75,11.80 207.76,12.64 207.49,13.77 219.66,17.73 220.61,15.97 221.17,15.68 221.80,15.78 222.49,16.28">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>

    <junction id=":B1_8_0" type="internal" x="349.19" y="181.81" incLanes=":B1_2_0 B2B1_0 B2B1_1" intLanes=":B1_4_0 :B1_6_0 :B1_6_1"/>
    <junction id=":B2_8_0" type="internal" x="221.27" y="366.32" incLanes=":B2_2_0 B3B2_0 B3B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":B3_8_0" type="internal" x="6.24" y="301.68" incLanes=":B3_2_0 B4B3_0 B4B3_1" intLanes=":B3_4_0 :B3_6_0 :B3_6_1"/>
    <junction id=":B4_8_0" type="internal" x="1.28" y="77.21" incLanes=":B4_2_0 B5B4_0 B5B4_1" intLanes=":B4_4_0 :B4_6_0 :B4_6_1"/>
    <junction id=":B5_8_0" type="internal" x="213.24" y="3.12" incLanes=":B5_5_0 B1B5_0 B1B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_7_0"/>

    <connection from="A1B1" to="B1B5" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3B4" fromLane="1" toLane="1" via=":B3_4_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" dir="r" state="m"/>
    <connection from="A1B4" to="B4B5" fromLane="1" toLane="1" via=":B4_4_0" dir="l" state="m"/>
    <connection from="A1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_6_0" dir="r" state="m"/>
    <connection from="A1B5" to="B5B1" fromLane="1" toLane="1" via=":B5_7_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="R" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="1" toLane="1" via=":A1_7_1" tl="A1" linkIndex="8" dir="R" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="B1A1" to="A1B5" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="L" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_0_1" dir="L" state="M"/>
    <connection from="B1B2" to="B2A1" fromLane="1" toLane="1" via=":B2_2_0" dir="l" state="m"/>
    <connection from="B1B5" to="B5A1" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="M"/>
    <connection from="B1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" dir="R" state="M"/>
    <connection from="B1B5" to="B5B4" fromLane="1" toLane="1" via=":B5_1_1" dir="R" state="M"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="R" state="O"/>
    <connection from="B2A1" to="A1B4" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="R" state="O"/>
    <connection from="B2A1" to="A1B5" fromLane="1" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="s" state="o"/>
    <connection from="B2A1" to="A1B5" fromLane="1" toLane="1" via=":A1_3_1" tl="A1" linkIndex="4" dir="s" state="o"/>
    <connection from="B2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B5" fromLane="0" toLane="0" via=":B1_6_0" dir="R" state="M"/>
    <connection from="B2B1" to="B1B5" fromLane="1" toLane="1" via=":B1_6_1" dir="R" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_0_0" dir="L" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_0_1" dir="L" state="M"/>
    <connection from="B2B3" to="B3A1" fromLane="1" toLane="1" via=":B3_2_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_22_0" tl="A1" linkIndex="22" dir="r" state="o"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="0" via=":A1_23_0" tl="A1" linkIndex="23" dir="R" state="o"/>
    <connection from="B3A1" to="A1B5" fromLane="1" toLane="1" via=":A1_23_1" tl="A1" linkIndex="24" dir="R" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="0" via=":A1_25_0" tl="A1" linkIndex="25" dir="s" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_25_1" tl="A1" linkIndex="26" dir="s" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="1" toLane="1" via=":A1_27_0" tl="A1" linkIndex="27" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" dir="R" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_6_1" dir="R" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_0_0" dir="L" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_0_1" dir="L" state="M"/>
    <connection from="B3B4" to="B4A1" fromLane="1" toLane="1" via=":B4_2_0" dir="l" state="m"/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_17_0" tl="A1" linkIndex="17" dir="r" state="o"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_18_0" tl="A1" linkIndex="18" dir="R" state="o"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_19_0" tl="A1" linkIndex="19" dir="s" state="O"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="1" via=":A1_19_1" tl="A1" linkIndex="20" dir="s" state="O"/>
    <connection from="B4A1" to="A1B3" fromLane="1" toLane="1" via=":A1_21_0" tl="A1" linkIndex="21" dir="l" state="o"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_5_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_6_0" dir="R" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_6_1" dir="R" state="M"/>
    <connection from="B4B5" to="B5B1" fromLane="0" toLane="0" via=":B5_3_0" dir="L" state="M"/>
    <connection from="B4B5" to="B5B1" fromLane="1" toLane="1" via=":B5_3_1" dir="L" state="M"/>
    <connection from="B4B5" to="B5A1" fromLane="1" toLane="1" via=":B5_5_0" dir="l" state="m"/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="R" state="o"/>
    <connection from="B5A1" to="A1B3" fromLane="0" toLane="0" via=":A1_14_0" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="B5A1" to="A1B3" fromLane="1" toLane="1" via=":A1_14_1" tl="A1" linkIndex="15" dir="s" state="o"/>
    <connection from="B5A1" to="A1B4" fromLane="1" toLane="1" via=":A1_16_0" tl="A1" linkIndex="16" dir="l" state="o"/>
    <connection from="B5B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="L" state="M"/>
    <connection from="B5B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_1" dir="L" state="M"/>
    <connection from="B5B1" to="B1A1" fromLane="1" toLane="1" via=":B1_2_0" dir="l" state="m"/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_5_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_6_0" dir="R" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_6_1" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_3" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_7" to="A1B3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_9" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_14" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_14" to="A1B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_16" to="A1B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_17" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_19" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_19" to="A1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_21" to="A1B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_22" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_23" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_23" to="A1B5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_25" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_25" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_27" to="A1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B1_2" to="B1A1" fromLane="0" toLane="1" via=":B1_8_0" dir="l" state="m"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B1_6" to="B1B5" fromLane="1" toLane="1" dir="R" state="M"/>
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
    <connection from=":B4_0" to="B4B5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B4_0" to="B4B5" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="1" via=":B4_8_0" dir="l" state="m"/>
    <connection from=":B4_8" to="B4A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_5" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_6" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_6" to="B4B3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B5_0" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B5_3" to="B5B1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B5_3" to="B5B1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B5_5" to="B5A1" fromLane="0" toLane="1" via=":B5_8_0" dir="l" state="m"/>
    <connection from=":B5_8" to="B5A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_6" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_7" to="B5B1" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
