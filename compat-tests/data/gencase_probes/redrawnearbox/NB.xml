<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:55:24">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="1">
                <pointref x="0" y="0" z="0" />
                <pointmin x="0" y="0" z="0" />
                <pointmax x="20" y="0" z="10" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="5" y="0" z="3" />
                        <size x="10" y="0" z="4" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <redrawnearbox times="2" targettp="void" bordertp="bound">
                        <point x="8.5" y="-1" z="0" />
                        <size x="3" y="2" z="10" />
                    </redrawnearbox>
                    <setmkbound mk="2" />
                    <setboxlimitmode mode="full" />
                    <redrawnearbox targettp="void" bordertp="bound" bordermk="0">
                        <point x="0" y="-1" z="8" />
                        <size x="6.4" y="2" z="1" />
                    </redrawnearbox>
                    <setboxlimitmode mode="inner" />
                    <move x="1" y="0" z="0" />
                    <setmkvoid />
                    <redrawnearbox times="2" targettp="bound" targetmk="0" bordertp="void">
                        <point x="11" y="-1" z="0" />
                        <size x="4" y="2" z="5" />
                    </redrawnearbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="1" />
            <parameter key="TimeOut" value="0.1" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="60" nb="60" nbf="60" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="4" y="0" z="1" />
                    <posmax x="15" y="0" z="9" />
                </positions>
                <fixed count="60" id="0-59" mkcount="3" mkvalues="10-12" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="49" />
            <fixed mkbound="1" mk="11" begin="49" count="8" />
            <fixed mkbound="2" mk="12" begin="57" count="3" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="1" units_comment="metres (m)" />
            <h value="1.6970562748" units_comment="metres (m)" />
            <b value="0" units_comment="Pascal (Pa)" />
            <massbound value="1000" units_comment="kg" />
            <massfluid value="1000" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1" />
    </execution>
</case>
